//! Flattening nested systems: bound values handed on through systems' connectors, and
//! connections resolved through them to the component variables at their ends.

use super::context::P;
use super::*;
use crate::error::Result;
use std::collections::BTreeMap;

/// An end of a connection while flattening.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum End {
    /// (component index, connector).
    Comp(usize, String),
    /// A system's own connector, by its full name (`inner.port`, or `port` at the top).
    Port(String),
}

pub(super) struct Edge {
    pub(super) from: End,
    pub(super) to: End,
    /// Transformation and the line of its element.
    pub(super) xf: Option<(Transformation, usize)>,
    pub(super) suppress_units: bool,
    pub(super) line: usize,
}

/// Everything collected from the system and its nested systems.
#[derive(Default)]
pub(super) struct Flat {
    pub(super) components: Vec<SsdComponent>,
    pub(super) edges: Vec<Edge>,
    /// Full name of every system connector → its line.
    pub(super) ports: BTreeMap<String, usize>,
    /// Values bound to system connectors (later bindings win).
    pub(super) port_values: BTreeMap<String, SsdParameter>,
    /// System-level bindings that name nothing of the system, by full name.
    pub(super) unresolved: Vec<SsdParameter>,
}

impl P<'_> {
    /// Routes one system-level binding to a system connector or an element's variable; one
    /// that names neither is kept in `flat.unresolved` (SSP 1.0 section 5.3.5: names of a
    /// parameter source that match no variable of the system are ignored).
    pub(super) fn bind(
        &self,
        mut prm: SsdParameter,
        prefix: &str,
        comps: &BTreeMap<String, usize>,
        systems: &[String],
        flat: &mut Flat,
    ) {
        let full = format!("{prefix}{}", prm.name);
        if flat.ports.contains_key(&full) {
            prm.name = full.clone();
            flat.port_values.insert(full, prm);
            return;
        }
        // The longest element name that prefixes the binding's name.
        let name = prm.name.clone();
        for (elem, &i) in comps.iter().rev() {
            if let Some(var) = name
                .strip_prefix(elem.as_str())
                .and_then(|r| r.strip_prefix('.'))
            {
                prm.name = var.to_string();
                flat.components[i].parameters.push(prm);
                return;
            }
        }
        for s in systems {
            if let Some(rest) = name
                .strip_prefix(s.as_str())
                .and_then(|r| r.strip_prefix('.'))
            {
                // A binding of the nested system's connector (or deeper).
                let inner = format!("{prefix}{s}.{rest}");
                if flat.ports.contains_key(&inner) {
                    prm.name = inner.clone();
                    flat.port_values.insert(inner, prm);
                    return;
                }
                // Deeper names: find the component whose full name prefixes it.
                for c in flat.components.iter_mut().rev() {
                    if let Some(var) = inner
                        .strip_prefix(c.name.as_str())
                        .and_then(|r| r.strip_prefix('.'))
                    {
                        prm.name = var.to_string();
                        c.parameters.push(prm);
                        return;
                    }
                }
            }
        }
        prm.name = full;
        flat.unresolved.push(prm);
    }

    /// Turns the collected edges into component-to-component connections and hands values
    /// bound to system connectors on to the component variables they are connected to.
    pub(super) fn resolve(&self, flat: &mut Flat) -> Result<Vec<SsdConnection>> {
        let mut into_port: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
        for (k, e) in flat.edges.iter().enumerate() {
            if let End::Port(p) = &e.to {
                into_port.entry(p.as_str()).or_default().push(k);
            }
        }
        for (p, ks) in &into_port {
            if ks.len() > 1 {
                return Err(self.err(
                    flat.edges[ks[1]].line,
                    format!(
                        "system connector {p} has two sources (connections in lines {} and {})",
                        flat.edges[ks[0]].line, flat.edges[ks[1]].line
                    ),
                ));
            }
        }
        let mut out = Vec::new();
        let mut handed = Vec::new();
        for e in &flat.edges {
            let End::Comp(ci, conn) = &e.to else {
                continue;
            };
            let mut xf = e.xf.clone();
            let mut suppress = e.suppress_units;
            let mut from = e.from.clone();
            let mut hops = 0;
            let source = loop {
                match from {
                    End::Comp(si, sc) => break Some(Ok((si, sc))),
                    End::Port(p) => {
                        hops += 1;
                        if hops > flat.edges.len() {
                            return Err(self.err(
                                e.line,
                                format!("connections through system connector {p} form a loop"),
                            ));
                        }
                        match into_port.get(p.as_str()) {
                            Some(ks) => {
                                let prev = &flat.edges[ks[0]];
                                xf = self.compose(prev.xf.as_ref(), xf.as_ref())?;
                                suppress |= prev.suppress_units;
                                from = prev.from.clone();
                            }
                            None => break flat.port_values.get(&p).cloned().map(Err),
                        }
                    }
                }
            };
            match source {
                Some(Ok((si, sc))) => out.push(SsdConnection {
                    start_element: flat.components[si].name.clone(),
                    start_connector: sc,
                    end_element: flat.components[*ci].name.clone(),
                    end_connector: conn.clone(),
                    line: e.line,
                    transformation: xf,
                    suppress_unit_conversion: suppress,
                }),
                // A value bound to a system connector, handed on through the connection.
                Some(Err(mut prm)) => {
                    if let Some((t, line)) = &xf {
                        prm.value = t
                            .apply(&prm.value)
                            .map_err(|m| self.err(*line, format!("parameter {}: {m}", prm.name)))?;
                    }
                    prm.name = conn.clone();
                    handed.push((*ci, prm));
                }
                // An unbound, unconnected system input: the component input keeps its start.
                None => {}
            }
        }
        for (ci, prm) in handed {
            flat.components[ci].parameters.push(prm);
        }
        Ok(out)
    }

    pub(super) fn compose(
        &self,
        first: Option<&(Transformation, usize)>,
        then: Option<&(Transformation, usize)>,
    ) -> Result<Option<(Transformation, usize)>> {
        Ok(match (first, then) {
            (None, t) | (t, None) => t.cloned(),
            (Some((a, la)), Some((b, lb))) => {
                let c = b.after(a).ok_or_else(|| {
                    self.err(
                        *lb,
                        format!(
                            "{} follows {} (line {la}) through a system connector: different kinds of transformation cannot be chained",
                            b.element(),
                            a.element()
                        ),
                    )
                })?;
                Some((c, *lb))
            }
        })
    }
}
