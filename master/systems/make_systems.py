#!/usr/bin/env python3
"""Writes the paper's systems as SSP 1.0 system structure descriptions (one .ssd per system).

Run from anywhere: python3 master/systems/make_systems.py. The .ssd files are committed; this script is
how they are kept consistent with each other. `cargo xtask fmus` packages each into target/ssp/<name>.ssp.
"""

import pathlib
from xml.sax.saxutils import quoteattr

HERE = pathlib.Path(__file__).resolve().parent


class System:
    def __init__(self, name, description, stop_time, order):
        self.name, self.description, self.stop_time, self.order = name, description, stop_time, order
        self.components = {}  # name -> (fmu, {connector: (kind, type)}, {param: (type, value)})
        self.connections = []

    def component(self, name, fmu, **params):
        self.components[name] = (fmu, {}, {})
        for key, value in params.items():
            self.param(name, key, value)

    def param(self, comp, key, value):
        key = key.replace("__", ".")
        ty = {bool: "Boolean", int: "Integer", float: "Real", str: "String"}[type(value)]
        self.components[comp][2][key] = (ty, value)
        self.components[comp][1].setdefault(key, ("parameter", ty))

    def connect(self, a, av, b, bv, ty="Real"):
        self.components[a][1][av] = ("output", ty)
        self.components[b][1][bv] = ("input", ty)
        self.connections.append((a, av, b, bv))

    def xml(self):
        out = ['<?xml version="1.0" encoding="UTF-8"?>']
        out.append(
            '<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"'
            ' xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"'
            ' xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
            f' xmlns:gos="urn:gos:ssp-execution" version="1.0" name={quoteattr(self.name)}>'
        )
        out.append(f"  <ssd:System name={quoteattr(self.name)} description={quoteattr(self.description)}>")
        out.append("    <ssd:Elements>")
        for name, (fmu, connectors, params) in self.components.items():
            out.append(
                f'      <ssd:Component name={quoteattr(name)} type="application/x-fmu-sharedlibrary"'
                f' source="resources/{fmu}.fmu">'
            )
            out.append("        <ssd:Connectors>")
            for cname, (kind, ty) in connectors.items():
                out.append(f"          <ssd:Connector name={quoteattr(cname)} kind=\"{kind}\"><ssc:{ty}/></ssd:Connector>")
            out.append("        </ssd:Connectors>")
            if params:
                out.append("        <ssd:ParameterBindings>")
                out.append("          <ssd:ParameterBinding>")
                out.append("            <ssd:ParameterValues>")
                out.append(f'              <ssv:ParameterSet version="1.0" name={quoteattr(name + "_parameters")}>')
                out.append("                <ssv:Parameters>")
                for key, (ty, value) in params.items():
                    text = str(value).lower() if ty == "Boolean" else str(value)
                    out.append(
                        f"                  <ssv:Parameter name={quoteattr(key)}><ssv:{ty} value={quoteattr(text)}/></ssv:Parameter>"
                    )
                out.append("                </ssv:Parameters>")
                out.append("              </ssv:ParameterSet>")
                out.append("            </ssd:ParameterValues>")
                out.append("          </ssd:ParameterBinding>")
                out.append("        </ssd:ParameterBindings>")
            out.append("      </ssd:Component>")
        out.append("    </ssd:Elements>")
        out.append("    <ssd:Connections>")
        for a, av, b, bv in self.connections:
            out.append(
                f"      <ssd:Connection startElement={quoteattr(a)} startConnector={quoteattr(av)}"
                f" endElement={quoteattr(b)} endConnector={quoteattr(bv)}/>"
            )
        out.append("    </ssd:Connections>")
        out.append("    <ssc:Annotations>")
        out.append('      <ssc:Annotation type="org.gos.execution">')
        out.append(f'        <gos:Execution algorithm="gauss-seidel" order="{",".join(self.order)}" stepSize="0.1"/>')
        out.append("      </ssc:Annotation>")
        out.append("    </ssc:Annotations>")
        out.append("  </ssd:System>")
        out.append(f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{self.stop_time}"/>')
        out.append("</ssd:SystemStructureDescription>")
        return "\n".join(out) + "\n"


WHEELS = range(1, 5)
FINGERS = range(1, 16)


def wheeled(name, description, controller, framework, post_mode="qlearning"):
    ctrls = ["ctrl"] if controller == "Primitives4" else [f"ctrl{i}" for i in WHEELS]
    order = (["pre"] if framework else []) + ctrls + (["post"] if framework else []) + ["plant"]
    s = System(name, description, 960.0, order)
    if framework:
        s.component("pre", "Preprocessing4")
    if controller == "Primitives4":
        s.component("ctrl", "Primitives4")
    else:
        for c in ctrls:
            s.component(c, "Homeokinesis1", eps=0.1, learn_bias=False)
    if framework:
        s.component("post", "Postprocessing4", mode=post_mode, seed=1)
    s.component("plant", "WheeledRobot", seed=1, goal_timeout=50.0)
    for i in WHEELS:
        ctrl, cx, cy = ("ctrl", f"x[{i}]", f"y[{i}]") if controller == "Primitives4" else (f"ctrl{i}", "x[1]", "y[1]")
        if framework:
            s.connect("plant", f"wheel_velocity[{i}]", "pre", f"xR[{i}]")
            s.connect("plant", f"wheel_velocity[{i}]", "post", f"xR[{i}]")
            for v in ("yR", "p", "q"):
                s.connect("post", f"{v}[{i}]", "pre", f"{v}[{i}]")
            s.connect("pre", f"xC[{i}]", ctrl, cx)
            s.connect(ctrl, cy, "post", f"yC[{i}]")
            s.connect("post", f"yR[{i}]", "plant", f"motor[{i}]")
        else:
            s.connect("plant", f"wheel_velocity[{i}]", ctrl, cx)
            s.connect(ctrl, cy, "plant", f"motor[{i}]")
    if framework:
        s.connect("plant", "goal_angle", "post", "goal_angle")
        s.connect("plant", "goal_index", "post", "goal_index", "Integer")
    return s


def hand(name, description, framework):
    order = ["pre", "ctrl", "post", "plant"] if framework else ["ctrl", "plant"]
    s = System(name, description, 600.0, order)
    if framework:
        s.component("pre", "Preprocessing15")
    s.component("ctrl", "Homeokinesis15", eps=0.01, s4avg=20, c_init=1.2)
    if framework:
        s.component("post", "Postprocessing15", mode="schedule", p_open=0.4, q_open=-0.4, ramp_time=2.0)
    s.component("plant", "Hand", seed=1, drop_start=300.0)
    for i in FINGERS:
        if framework:
            s.connect("plant", f"angle[{i}]", "pre", f"xR[{i}]")
            for v in ("yR", "p", "q"):
                s.connect("post", f"{v}[{i}]", "pre", f"{v}[{i}]")
            s.connect("pre", f"xC[{i}]", "ctrl", f"x[{i}]")
            s.connect("ctrl", f"y[{i}]", "post", f"yC[{i}]")
            s.connect("post", f"yR[{i}]", "plant", f"motor[{i}]")
        else:
            s.connect("plant", f"angle[{i}]", "ctrl", f"x[{i}]")
            s.connect("ctrl", f"y[{i}]", "plant", f"motor[{i}]")
    if framework:
        s.connect("plant", "object_present", "post", "trigger", "Boolean")
    return s


SYSTEMS = [
    wheeled("wheeled_framework", "Four-wheeled robot: 4 homeokinetic controllers guided by Pre/Post with Q-learning",
            "Homeokinesis1", True),
    wheeled("wheeled_direct", "Four-wheeled robot: 4 homeokinetic controllers wired directly (no framework)",
            "Homeokinesis1", False),
    wheeled("wheeled_primitives", "Four-wheeled robot: the Primitives4 controller inside the framework (Q-learning)",
            "Primitives4", True),
    hand("hand_framework", "Hand: homeokinetic control opened by the framework's schedule before each drop", True),
    hand("hand_direct", "Hand: homeokinetic control wired directly (no framework)", False),
]

if __name__ == "__main__":
    for system in SYSTEMS:
        path = HERE / f"{system.name}.ssd"
        path.write_text(system.xml())
        print(f"wrote {path}")
