//! Parser of FMI 3.0 `modelDescription.xml` (FMI 3.0, section 2.4) into the master's scalar
//! view: every variable, and every element of an array variable, becomes one
//! [`ScalarVariable`] (elements named `x[1]`, `C[1,2]`: 1-based, row-major), carrying its
//! exact type and FMI 3.0 value reference in [`Fmi3Element`].
//!
//! Storage in the master: Float32/Float64 as Real (f64 holds a Float32 exactly), every
//! integer type and Enumeration as Integer (i128 holds Int64 and UInt64 alike; a value outside
//! its type's range is an error, never truncated), Boolean as Boolean, String as String, Binary as String holding hex digits (as
//! the standard writes Binary start values). `<ModelExchange>` (section 3.3) and the
//! continuous states, derivatives and event indicators of `<ModelStructure>` are read for the
//! Model Exchange import. Refused here, with one error naming the feature: a Scheduled
//! Execution only FMU and Clock variables.

use super::model_description::{
    names_of_units_and_categories, parse_bool, CoSimulation, Fmi3Element, Fmi3Facts,
    ModelDescription, ModelExchange, Parser, ScalarVariable,
};
use crate::error::{Error, Result};
use crate::xmltree::Element;
use fmi2_abi::fmi3::Fmi3Type;
use fmi2_abi::{Causality, Initial, Value, VarType, Variability};
use std::collections::HashMap;
use std::path::Path;

/// The master's storage type of an FMI 3.0 type (`None`: Clock, refused).
pub fn storage(ty: Fmi3Type) -> Option<VarType> {
    Some(match ty {
        Fmi3Type::Float32 | Fmi3Type::Float64 => VarType::Real,
        Fmi3Type::Boolean => VarType::Boolean,
        Fmi3Type::String | Fmi3Type::Binary => VarType::String,
        Fmi3Type::Clock => return None,
        _ => VarType::Integer,
    })
}

/// The largest array the master sizes by a structural parameter (elements).
const MAX_STRUCTURAL_SIZE: i128 = 1_000_000;

/// Parses the root `<fmiModelDescription fmiVersion="3.0">` with the structural parameters
/// `values` (FMI 3.0 value reference, value) in place of their start values: the one place
/// where a description and structural values become the scalar view (FMI 3.0 section 2.4.7.1:
/// a `<Dimension valueReference>` takes the parameter's value after Configuration Mode). A
/// value that does not fit the parameter (its type's range, its min and max; 0 unless min
/// allows it) is an error naming variable and value.
pub(super) fn parse(
    root: &Element,
    path: &Path,
    values: &[(u32, i128)],
) -> Result<ModelDescription> {
    let p = Parser {
        path: path.to_path_buf(),
    };
    let version = p.required(root, "fmiVersion")?.trim().to_string();
    if !version.starts_with("3.") && version != "3" {
        return Err(p.err(root, format!("fmiVersion=\"{version}\" is not FMI 3.0")));
    }
    let me_el = root.child("ModelExchange");
    // FMI 3.0 section 3.3: <ModelExchange> carries the attributes it shares with
    // <CoSimulation> (2.4.1); a Model Exchange only FMU takes them from there.
    let cs_el = root.child("CoSimulation").or(me_el).ok_or_else(|| {
        let what = if root.child("ScheduledExecution").is_some() {
            " (it is a Scheduled Execution FMU: FMI 3.0 Scheduled Execution is not supported)"
        } else {
            ""
        };
        p.err(
            root,
            format!(
                "neither a Co-Simulation nor a Model Exchange FMU: no <CoSimulation> and no \
                 <ModelExchange> element{what}"
            ),
        )
    })?;
    let has_co_simulation = cs_el.name == "CoSimulation";
    let model_exchange = match me_el {
        None => None,
        Some(me) => Some(ModelExchange {
            model_identifier: p.required(me, "modelIdentifier")?.to_string(),
            // FMI 3.0 section 3.3: needsCompletedIntegratorStep, false by default.
            needs_completed_integrator_step: p.bool_attr(me, "needsCompletedIntegratorStep")?,
            can_get_and_set_fmu_state: p.bool_attr(me, "canGetAndSetFMUState")?,
            can_serialize_fmu_state: p.bool_attr(me, "canSerializeFMUState")?,
            provides_directional_derivative: p.bool_attr(me, "providesDirectionalDerivatives")?,
        }),
    };
    let co_simulation = CoSimulation {
        model_identifier: p.required(cs_el, "modelIdentifier")?.to_string(),
        needs_execution_tool: p.bool_attr(cs_el, "needsExecutionTool")?,
        // The master's integrator takes communication steps of any length.
        can_handle_variable_communication_step_size: !has_co_simulation
            || p.bool_attr(cs_el, "canHandleVariableCommunicationStepSize")?,
        can_interpolate_inputs: p.bool_attr(cs_el, "canInterpolateInputs")?,
        max_output_derivative_order: match cs_el.attr("maxOutputDerivativeOrder") {
            None => 0,
            Some(v) => v.trim().parse().map_err(|_| {
                p.err(
                    cs_el,
                    format!("maxOutputDerivativeOrder=\"{v}\" is not an integer"),
                )
            })?,
        },
        can_run_asynchronuously: false,
        can_be_instantiated_only_once_per_process: p
            .bool_attr(cs_el, "canBeInstantiatedOnlyOncePerProcess")?,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: p.bool_attr(cs_el, "canGetAndSetFMUState")?,
        can_serialize_fmu_state: p.bool_attr(cs_el, "canSerializeFMUState")?,
        provides_directional_derivative: p.bool_attr(cs_el, "providesDirectionalDerivatives")?,
    };
    let mut facts = Fmi3Facts {
        has_event_mode: p.bool_attr(cs_el, "hasEventMode")?,
        provides_intermediate_update: p.bool_attr(cs_el, "providesIntermediateUpdate")?,
        can_return_early: p.bool_attr(cs_el, "canReturnEarlyAfterIntermediateUpdate")?,
        has_model_exchange: me_el.is_some(),
        ..Fmi3Facts::default()
    };
    let default_experiment = p.default_experiment(root)?;
    let (units, log_categories) = names_of_units_and_categories(root);
    // Type definitions (2.4.4): enumerations' items, and the defaults a variable inherits.
    let mut enumerations = Vec::new();
    let mut type_defs: HashMap<String, &Element> = HashMap::new();
    if let Some(td) = root.child("TypeDefinitions") {
        for t in &td.children {
            let Some(name) = t.attr("name") else { continue };
            type_defs.insert(name.to_string(), t);
            if t.name == "EnumerationType" {
                let mut items = Vec::new();
                for it in t.children_named("Item") {
                    let iname = p.required(it, "name")?.to_string();
                    let text = p.required(it, "value")?;
                    // Item values are Int64 (FMI 3.0 section 2.4.4).
                    let value = text.trim().parse::<i64>().map_err(|_| {
                        p.err(
                            it,
                            format!(
                                "enumeration {name}: item {iname}: value=\"{text}\" is not an Int64"
                            ),
                        )
                    })?;
                    items.push((iname, i128::from(value)));
                }
                enumerations.push((name.to_string(), items));
            }
            if t.name == "ClockType" {
                return Err(p.err(
                    t,
                    format!("<ClockType name=\"{name}\">: Clocks are not supported by this master"),
                ));
            }
        }
    }
    let vars_el: Vec<&Element> = root
        .child("ModelVariables")
        .map(|mv| mv.children.iter().collect())
        .unwrap_or_default();
    // Structural parameters' values size arrays (2.4.7.1 <Dimension valueReference>): their
    // start values unless configured.
    let mut structural: HashMap<u32, usize> = HashMap::new();
    let mut structural_names: HashMap<u32, String> = HashMap::new();
    for el in &vars_el {
        if el.attr("causality") == Some("structuralParameter") {
            if let Some(vr) = el
                .attr("valueReference")
                .and_then(|v| v.trim().parse::<u32>().ok())
            {
                structural_names.insert(vr, el.attr("name").unwrap_or("").to_string());
                if let Some(n) = el
                    .attr("start")
                    .and_then(|s| s.trim().parse::<usize>().ok())
                {
                    structural.insert(vr, n);
                }
            }
        }
    }
    for &(vr, value) in values {
        let el = vars_el
            .iter()
            .find(|el| {
                el.attr("causality") == Some("structuralParameter")
                    && el.attr("valueReference").map(str::trim) == Some(&vr.to_string())
            })
            .ok_or_else(|| {
                p.err(
                    root,
                    format!("value reference {vr} is no structural parameter"),
                )
            })?;
        let name = el.attr("name").unwrap_or("");
        let bad = |why: String| {
            Error::archive(
                path.parent().unwrap_or(path),
                format!("structural parameter {name} = {value}: {why}"),
            )
        };
        let ty = Fmi3Type::from_xml_name(&el.name)
            .filter(|t| t.integer_range().is_some() && *t != Fmi3Type::Enumeration)
            .ok_or_else(|| bad(format!("a {} does not size arrays", el.name)))?;
        in_range(ty, value).map_err(bad)?;
        let bound = |attr: &str| el.attr(attr).and_then(|v| v.trim().parse::<i128>().ok());
        let min = bound("min").unwrap_or(1);
        if value < min {
            let whence = match el.attr("min") {
                Some(m) => format!("min=\"{m}\" in modelDescription.xml"),
                None => {
                    "no min in modelDescription.xml: an array of no elements needs min=\"0\"".into()
                }
            };
            return Err(bad(format!("below its minimum {min} ({whence})")));
        }
        if let Some(max) = bound("max").filter(|&m| value > m) {
            return Err(bad(format!(
                "above its maximum {max} (max of modelDescription.xml)"
            )));
        }
        if value > MAX_STRUCTURAL_SIZE {
            return Err(bad(format!(
                "above {MAX_STRUCTURAL_SIZE}, the largest array this master sizes"
            )));
        }
        structural.insert(vr, value as usize);
    }
    let mut variables: Vec<ScalarVariable> = Vec::new();
    let mut by_vr: HashMap<u32, Vec<usize>> = HashMap::new();
    // Each derivative's `derivative` attribute: its state's value reference (2.4.7.4).
    let mut state_of: HashMap<u32, u32> = HashMap::new();
    for el in &vars_el {
        let Some(ty) = Fmi3Type::from_xml_name(&el.name) else {
            continue;
        };
        let name = p.required(el, "name")?.to_string();
        let ctx = |m: String| p.err(el, format!("variable {name}: {m}"));
        if ty == Fmi3Type::Clock {
            return Err(ctx(
                "Clock variables are not supported by this master (FMI 3.0 section 2.4.7.5)".into(),
            ));
        }
        if el.attr("clocks").is_some() {
            return Err(ctx(
                "clocked variables (attribute clocks) are not supported by this master".into(),
            ));
        }
        let vr_text = p.required(el, "valueReference")?;
        let vr: u32 = vr_text.trim().parse().map_err(|_| {
            ctx(format!(
                "valueReference=\"{vr_text}\" is not an unsigned integer"
            ))
        })?;
        if by_vr.contains_key(&vr) {
            return Err(ctx(format!("valueReference {vr} is used twice")));
        }
        let text = el.attr("causality").unwrap_or("local");
        let is_structural = text == "structuralParameter";
        let causality = if is_structural {
            Causality::Parameter
        } else {
            Causality::from_name(text)
                .ok_or_else(|| ctx(format!("unknown causality \"{text}\"")))?
        };
        let default_var = if matches!(ty, Fmi3Type::Float32 | Fmi3Type::Float64) {
            "continuous"
        } else {
            "discrete"
        };
        let text = el.attr("variability").unwrap_or(default_var);
        let variability = Variability::from_name(text)
            .ok_or_else(|| ctx(format!("unknown variability \"{text}\"")))?;
        let initial = match el.attr("initial") {
            None => None,
            Some(text) => Some(
                Initial::from_name(text)
                    .ok_or_else(|| ctx(format!("unknown initial \"{text}\"")))?,
            ),
        };
        let mut dims = Vec::new();
        let mut sized_by = Vec::new();
        for d in el.children_named("Dimension") {
            let n = match (d.attr("start"), d.attr("valueReference")) {
                (Some(s), _) => s.trim().parse::<usize>().map_err(|_| {
                    ctx(format!(
                        "<Dimension start=\"{s}\"> is not an unsigned integer"
                    ))
                })?,
                (None, Some(r)) => {
                    let r: u32 = r.trim().parse().map_err(|_| {
                        ctx(format!(
                            "<Dimension valueReference=\"{r}\"> is not a value reference"
                        ))
                    })?;
                    sized_by.push(structural_names.get(&r).cloned().unwrap_or_default());
                    *structural.get(&r).ok_or_else(|| {
                        ctx(format!(
                            "<Dimension valueReference=\"{r}\"> names no structural parameter with a start value"
                        ))
                    })?
                }
                (None, None) => {
                    return Err(ctx(
                        "<Dimension> has neither start nor valueReference".into()
                    ))
                }
            };
            dims.push(n);
        }
        let len = dims
            .iter()
            .try_fold(1usize, |a, &d| a.checked_mul(d))
            .filter(|&n| sized_by.is_empty() || n as i128 <= MAX_STRUCTURAL_SIZE)
            .ok_or_else(|| {
                ctx(format!(
                    "dimensions {dims:?} (structural parameters {}): more than \
                     {MAX_STRUCTURAL_SIZE} elements, the largest array this master sizes",
                    sized_by.join(", ")
                ))
            })?;
        let declared = el.attr("declaredType");
        let inherited = |attr: &str| -> Option<&str> {
            el.attr(attr).or_else(|| {
                declared
                    .and_then(|t| type_defs.get(t))
                    .and_then(|t| t.attr(attr))
            })
        };
        let stype = storage(ty).expect("clocks refused above");
        // Start values: an attribute list for numbers and Booleans, <Start value> children
        // for String and Binary (2.4.7.4, 2.4.7.6).
        let starts: Option<Vec<String>> = match ty {
            Fmi3Type::String | Fmi3Type::Binary => {
                let v: Vec<String> = el
                    .children_named("Start")
                    .filter_map(|s| s.attr("value").map(str::to_string))
                    .collect();
                (!v.is_empty()).then_some(v)
            }
            _ => el
                .attr("start")
                .map(|s| s.split_whitespace().map(str::to_string).collect()),
        };
        if let Some(s) = &starts {
            if s.len() != len && s.len() != 1 {
                return Err(ctx(format!("{} start values for {len} elements", s.len())));
            }
        }
        let bound = |attr: &str| -> Result<Option<f64>> {
            match inherited(attr) {
                None => Ok(None),
                Some(v) => v
                    .trim()
                    .parse::<f64>()
                    .map(Some)
                    .map_err(|_| ctx(format!("{attr}=\"{v}\" is not a number"))),
            }
        };
        let (min, max) = (bound("min")?, bound("max")?);
        let unit = inherited("unit").map(str::to_string);
        let description = el.attr("description").unwrap_or("").to_string();
        if !dims.is_empty() {
            facts.arrays.push((name.clone(), dims.clone()));
        }
        if !sized_by.is_empty() {
            facts.sized_by.push((name.clone(), sized_by));
        }
        facts.variables += 1;
        let mut indices = Vec::with_capacity(len);
        // A configured structural parameter holds its value from Configuration Mode on.
        let configured = values.iter().rev().find(|(r, _)| is_structural && *r == vr);
        for index in 0..len {
            let start = match (&starts, configured) {
                (_, Some(&(_, x))) => Some(Value::Integer(x)),
                (None, None) => None,
                (Some(s), None) => {
                    let text = if s.len() == 1 { &s[0] } else { &s[index] };
                    Some(start_value(ty, text).map_err(|m| ctx(format!("start: {m}")))?)
                }
            };
            indices.push(variables.len());
            variables.push(ScalarVariable {
                name: element_name(&name, &dims, index),
                value_reference: variables.len() as u32,
                description: description.clone(),
                causality,
                variability,
                initial,
                ty: stype,
                is_enumeration: ty == Fmi3Type::Enumeration,
                start,
                min,
                max,
                unit: unit.clone(),
                declared_type: declared.map(str::to_string),
                line: el.line,
                fmi3: Some(Fmi3Element {
                    ty,
                    vr,
                    index,
                    len,
                    dims: dims.clone(),
                    structural: is_structural,
                }),
            });
        }
        by_vr.insert(vr, indices);
        if let Some(d) = el.attr("derivative") {
            let d: u32 = d
                .trim()
                .parse()
                .map_err(|_| ctx(format!("derivative=\"{d}\" is not a value reference")))?;
            state_of.insert(vr, d);
        }
    }
    for (i, a) in variables.iter().enumerate() {
        if variables[..i].iter().any(|b| b.name == a.name) {
            return Err(Error::Xml {
                path: p.path.clone(),
                line: Some(a.line),
                message: format!("variable {} is declared twice", a.name),
            });
        }
    }
    // <Output>, <ContinuousStateDerivative> and <EventIndicator> of <ModelStructure>
    // (2.4.8): the variables they name, each element of an array one.
    let structure = |kind: &str| -> Result<Vec<(u32, Vec<usize>)>> {
        let mut out = Vec::new();
        if let Some(ms) = root.child("ModelStructure") {
            for o in ms.children_named(kind) {
                let text = p.required(o, "valueReference")?;
                let found = text
                    .trim()
                    .parse::<u32>()
                    .ok()
                    .and_then(|vr| Some((vr, by_vr.get(&vr)?.clone())));
                out.push(found.ok_or_else(|| {
                    p.err(
                        o,
                        format!("<{kind} valueReference=\"{text}\"> names no variable"),
                    )
                })?);
            }
        }
        Ok(out)
    };
    let outputs: Vec<usize> = structure("Output")?
        .into_iter()
        .flat_map(|(_, i)| i)
        .collect();
    let mut derivatives = Vec::new();
    let mut states = Vec::new();
    for (vr, idx) in structure("ContinuousStateDerivative")? {
        derivatives.extend(idx.iter().copied());
        if let Some(s) = state_of.get(&vr).and_then(|s| by_vr.get(s)) {
            states.extend(s.iter().copied());
        }
    }
    if states.len() != derivatives.len() {
        states.clear();
    }
    let number_of_event_indicators = structure("EventIndicator")?
        .iter()
        .map(|(_, i)| i.len())
        .sum();
    Ok(ModelDescription {
        fmi_version: version,
        model_name: p.required(root, "modelName")?.to_string(),
        guid: p.required(root, "instantiationToken")?.to_string(),
        description: root.attr("description").unwrap_or("").to_string(),
        generation_tool: root.attr("generationTool").unwrap_or("").to_string(),
        co_simulation,
        has_co_simulation,
        model_exchange,
        number_of_event_indicators,
        derivatives,
        states,
        default_experiment,
        units,
        log_categories,
        variables,
        enumerations,
        outputs,
        fmi3: Some(facts),
    })
}

/// `x` for a scalar, `x[2]` or `C[1,3]` for an element (1-based, row-major; fmpy's names).
pub fn element_name(name: &str, dims: &[usize], index: usize) -> String {
    if dims.is_empty() {
        return name.to_string();
    }
    let mut sub = vec![0; dims.len()];
    let mut rest = index;
    for (k, &d) in dims.iter().enumerate().rev() {
        sub[k] = rest % d.max(1) + 1;
        rest /= d.max(1);
    }
    let sub: Vec<String> = sub.iter().map(|s| s.to_string()).collect();
    format!("{name}[{}]", sub.join(","))
}

/// A start value of an FMI 3.0 type as the master stores it (every integer type whole in
/// the master's `i128` Integer; outside its type's range it is an error).
pub fn start_value(ty: Fmi3Type, s: &str) -> std::result::Result<Value, String> {
    let t = s.trim();
    match ty {
        Fmi3Type::Float64 => t
            .parse::<f64>()
            .map(Value::Real)
            .map_err(|_| format!("\"{s}\" is not a Float64")),
        // The value the FMU holds: rounded to f32, then widened exactly.
        Fmi3Type::Float32 => t
            .parse::<f32>()
            .map(|x| Value::Real(x as f64))
            .map_err(|_| format!("\"{s}\" is not a Float32")),
        Fmi3Type::Boolean => parse_bool(t)
            .map(Value::Boolean)
            .ok_or_else(|| format!("\"{s}\" is not a Boolean (true/false/1/0)")),
        Fmi3Type::String => Ok(Value::String(s.to_string())),
        Fmi3Type::Binary => {
            hex_decode(t)?;
            Ok(Value::String(t.to_ascii_lowercase()))
        }
        Fmi3Type::Clock => Err("Clock variables are not supported".into()),
        _ => {
            let v = t
                .parse::<i128>()
                .map_err(|_| format!("\"{s}\" is not an {}", ty.xml_name()))?;
            in_range(ty, v).map(Value::Integer)
        }
    }
}

/// `v` if it lies in the range of the integer type `ty` (Enumeration: Int64's, FMI 3.0
/// section 2.4.4), else an error; never a truncation.
pub fn in_range(ty: Fmi3Type, v: i128) -> std::result::Result<i128, String> {
    let (lo, hi) = ty
        .integer_range()
        .unwrap_or((i64::MIN.into(), i64::MAX.into()));
    if v < lo || v > hi {
        return Err(format!("{v} is outside the range of {}", ty.xml_name()));
    }
    Ok(v)
}

/// Hex digits (2.4.7.6: Binary start values; `0x` prefix allowed) as bytes.
pub fn hex_decode(s: &str) -> std::result::Result<Vec<u8>, String> {
    let t = s.trim();
    let t = t
        .strip_prefix("0x")
        .or_else(|| t.strip_prefix("0X"))
        .unwrap_or(t);
    if !t.len().is_multiple_of(2) {
        return Err(format!("\"{s}\" is not hex bytes (odd number of digits)"));
    }
    (0..t.len() / 2)
        .map(|i| {
            u8::from_str_radix(&t[2 * i..2 * i + 2], 16)
                .map_err(|_| format!("\"{s}\" is not hex bytes"))
        })
        .collect()
}

/// Bytes as lowercase hex digits.
pub fn hex_encode(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(2 * bytes.len());
    for b in bytes {
        out.push_str(&format!("{b:02x}"));
    }
    out
}
