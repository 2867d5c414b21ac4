//! Parser of FMI 2.0 `modelDescription.xml` for Co-Simulation and Model Exchange, lenient about everything it
//! does not need (vendor attributes and elements, annotations, namespaces).

use crate::error::{Error, Result};
use crate::xmltree::{self, Element};
pub use fmi2_abi::fmi3::Fmi3Type;
pub use fmi2_abi::{Causality, Initial, Value, VarType, Variability};
use std::path::{Path, PathBuf};

/// The `<CoSimulation>` element.
#[derive(Debug, Clone, PartialEq)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// The `<ModelExchange>` element (FMI 2.0 section 3.3.1).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelExchange {
    pub model_identifier: String,
    /// `completedIntegratorStepNotNeeded` false: `fmi2CompletedIntegratorStep` is called
    /// after every integrator step.
    pub needs_completed_integrator_step: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// The `<DefaultExperiment>` element; every attribute is optional.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// One `<ScalarVariable>`. Enumeration variables are read as [`VarType::Integer`].
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub ty: VarType,
    /// True if the type element was `<Enumeration>` (handled as Integer).
    pub is_enumeration: bool,
    pub start: Option<Value>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<String>,
    pub declared_type: Option<String>,
    /// Line of the element in the XML file.
    pub line: usize,
    /// FMI 3.0 only: the variable (or array element) this scalar entry stands for.
    pub fmi3: Option<Fmi3Element>,
}

impl ScalarVariable {
    /// The type of this variable's recorded column, as fmpy's recorder types it
    /// (fmpy/simulation.py `Recorder`): an FMI 3.0 variable its own type, an Enumeration
    /// `Int64` (fmpy reads it with fmi3GetInt64); FMI 2.0 `Real`, `Integer` (also an
    /// Enumeration) and `Boolean` as `Float64`, `Int32` and `Boolean`, the C types of
    /// fmi2Real, fmi2Integer and fmi2Boolean. The enum's order is fmpy's column order
    /// (Float32, Float64, Int8 ... UInt64, Boolean; FMI 2.0: Real, Integer, Boolean).
    pub fn record_type(&self) -> Fmi3Type {
        match (&self.fmi3, self.ty) {
            (Some(e), _) if e.ty == Fmi3Type::Enumeration => Fmi3Type::Int64,
            (Some(e), _) => e.ty,
            (None, VarType::Real) => Fmi3Type::Float64,
            (None, VarType::Integer) => Fmi3Type::Int32,
            (None, VarType::Boolean) => Fmi3Type::Boolean,
            (None, VarType::String) => Fmi3Type::String,
        }
    }
}

/// What an FMI 3.0 scalar entry is in the FMU: one variable, or one element of an array
/// variable (FMI 3.0, section 2.4.7.1: arrays are set and got as a whole, row-major).
#[derive(Debug, Clone, PartialEq)]
pub struct Fmi3Element {
    /// The exact type (Float32, UInt64, ...).
    pub ty: Fmi3Type,
    /// The FMI 3.0 value reference of the variable (shared by all elements of an array).
    pub vr: u32,
    /// The element's index in the flattened (row-major) array; 0 for a scalar.
    pub index: usize,
    /// The number of elements of the variable (1 for a scalar).
    pub len: usize,
    /// The array's dimensions (empty for a scalar).
    pub dims: Vec<usize>,
    /// causality="structuralParameter".
    pub structural: bool,
}

/// FMI 3.0 facts of a model description that the FMI 2.0 model has no place for.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Fmi3Facts {
    /// `<CoSimulation hasEventMode>` (accepted; the master does not use event mode).
    pub has_event_mode: bool,
    /// `<CoSimulation providesIntermediateUpdate>` (accepted; never requested).
    pub provides_intermediate_update: bool,
    /// `<CoSimulation canReturnEarlyAfterIntermediateUpdate>` (never requested).
    pub can_return_early: bool,
    /// `<ModelExchange>` is declared too (not used).
    pub has_model_exchange: bool,
    /// Number of FMI 3.0 variables (arrays counted once).
    pub variables: usize,
    /// The array variables: name and dimensions.
    pub arrays: Vec<(String, Vec<usize>)>,
    /// The arrays sized by structural parameters: name and the parameters' names.
    pub sized_by: Vec<(String, Vec<String>)>,
}

/// The parsed model description.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: String,
    pub generation_tool: String,
    /// The `<CoSimulation>` element; of a Model Exchange only FMU, the attributes both
    /// elements share (FMI 2.0 section 2.2.1: modelIdentifier, the FMU-state and
    /// instantiation flags) taken from `<ModelExchange>`, and `has_co_simulation` false.
    pub co_simulation: CoSimulation,
    /// A `<CoSimulation>` element was there.
    pub has_co_simulation: bool,
    /// The `<ModelExchange>` element, if any.
    pub model_exchange: Option<ModelExchange>,
    /// `numberOfEventIndicators` of the root (Model Exchange).
    pub number_of_event_indicators: usize,
    /// Indices into `variables` of `<ModelStructure><Derivatives>`: the derivatives of the
    /// continuous states, in the order of the state vector (FMI 2.0 section 3.3.2).
    pub derivatives: Vec<usize>,
    /// Indices into `variables` of the continuous states, parallel to `derivatives` (each
    /// derivative's `<Real derivative>`); empty if a derivative names no state.
    pub states: Vec<usize>,
    pub default_experiment: DefaultExperiment,
    /// Names of `<UnitDefinitions><Unit name=...>`.
    pub units: Vec<String>,
    /// Names of `<LogCategories><Category name=...>`.
    pub log_categories: Vec<String>,
    pub variables: Vec<ScalarVariable>,
    /// `<TypeDefinitions><SimpleType name=...><Enumeration>`: type name and its items
    /// (name, value), in file order (FMI 2.0 section 2.2.3).
    pub enumerations: Vec<(String, Vec<(String, i128)>)>,
    /// Indices into `variables` (0-based) of `<ModelStructure><Outputs>`.
    pub outputs: Vec<usize>,
    /// FMI 3.0 only (then `guid` holds the instantiationToken and the variables are the
    /// scalar view, whose value references are their indices in `variables`).
    pub fmi3: Option<Fmi3Facts>,
}

impl ModelDescription {
    /// Reads and parses a file.
    pub fn from_file(path: &Path) -> Result<ModelDescription> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        ModelDescription::parse(&text, path)
    }

    /// Parses XML text; `path` names the file in errors.
    pub fn parse(text: &str, path: &Path) -> Result<ModelDescription> {
        ModelDescription::parse_configured(text, path, &[])
    }

    /// [`ModelDescription::parse`] of an FMI 3.0 description with the structural parameters
    /// `values` (FMI 3.0 value reference, value) in place of their start values: the arrays
    /// they size take these sizes (see [`super::model_description3`]).
    pub fn parse_configured(
        text: &str,
        path: &Path,
        values: &[(u32, i128)],
    ) -> Result<ModelDescription> {
        let root = xmltree::parse(text, path)?;
        if root.name == "fmiModelDescription"
            && root
                .attr("fmiVersion")
                .is_some_and(|v| v.trim().starts_with('3'))
        {
            return super::model_description3::parse(&root, path, values);
        }
        if !values.is_empty() {
            return Err(Error::system(format!(
                "{}: structural parameters are FMI 3.0 only",
                path.display()
            )));
        }
        Parser {
            path: path.to_path_buf(),
        }
        .model(&root)
    }

    /// True for an FMI 3.0 model description.
    pub fn is_fmi3(&self) -> bool {
        self.fmi3.is_some()
    }

    /// A variable by name.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// [`ModelDescription::variable`], or for an element beyond the start size of an array
    /// sized by structural parameters (FMI 3.0 section 2.4.7.1) its first element: what an SSD
    /// may connect before the parameters are bound (the system builder checks the element
    /// against the configured size).
    pub fn variable_or_resizable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variable(name).or_else(|| {
            let (base, _) = name.split_once('[')?;
            self.fmi3
                .as_ref()?
                .sized_by
                .iter()
                .any(|(n, _)| n == base)
                .then(|| {
                    let prefix = format!("{base}[");
                    self.variables.iter().find(|v| v.name.starts_with(&prefix))
                })?
        })
    }

    /// The items (name, value) of an Enumeration variable's declared type.
    pub fn enumeration_items(&self, v: &ScalarVariable) -> Option<&[(String, i128)]> {
        let t = v.declared_type.as_deref()?;
        self.enumerations
            .iter()
            .find(|(n, _)| n == t)
            .map(|(_, items)| items.as_slice())
    }

    /// All output variables, in declaration order.
    pub fn output_variables(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }
}

/// Reads one model description (FMI 2.0 here, FMI 3.0 in `model_description3`); errors
/// name the file and the element's line.
pub(super) struct Parser {
    pub(super) path: PathBuf,
}

impl Parser {
    pub(super) fn err(&self, el: &Element, message: String) -> Error {
        Error::Xml {
            path: self.path.clone(),
            line: Some(el.line),
            message,
        }
    }

    /// `<DefaultExperiment>` (FMI 2.0 and 3.0 alike).
    pub(super) fn default_experiment(&self, root: &Element) -> Result<DefaultExperiment> {
        Ok(match root.child("DefaultExperiment") {
            None => DefaultExperiment::default(),
            Some(d) => DefaultExperiment {
                start_time: self.f64_attr(d, "startTime")?,
                stop_time: self.f64_attr(d, "stopTime")?,
                tolerance: self.f64_attr(d, "tolerance")?,
                step_size: self.f64_attr(d, "stepSize")?,
            },
        })
    }

    pub(super) fn required<'a>(&self, el: &'a Element, name: &str) -> Result<&'a str> {
        el.attr(name)
            .ok_or_else(|| self.err(el, format!("<{}> has no attribute {name}", el.name)))
    }

    pub(super) fn bool_attr(&self, el: &Element, name: &str) -> Result<bool> {
        match el.attr(name) {
            None => Ok(false),
            Some(v) => parse_bool(v).ok_or_else(|| {
                self.err(
                    el,
                    format!("<{}> attribute {name}=\"{v}\" is not a boolean", el.name),
                )
            }),
        }
    }

    pub(super) fn f64_attr(&self, el: &Element, name: &str) -> Result<Option<f64>> {
        match el.attr(name) {
            None => Ok(None),
            Some(v) => v.trim().parse::<f64>().map(Some).map_err(|_| {
                self.err(
                    el,
                    format!("<{}> attribute {name}=\"{v}\" is not a number", el.name),
                )
            }),
        }
    }

    fn model(&self, root: &Element) -> Result<ModelDescription> {
        if root.name != "fmiModelDescription" {
            return Err(self.err(
                root,
                format!(
                    "root element is <{}>, expected <fmiModelDescription>",
                    root.name
                ),
            ));
        }
        let version = self.required(root, "fmiVersion")?.trim().to_string();
        if version.starts_with('1') {
            return Err(self.err(
                root,
                format!("fmiVersion=\"{version}\": FMI 1.0 is not supported (this master runs FMI 2.0 and 3.0)"),
            ));
        }
        if !version.starts_with("2.") && version != "2" {
            return Err(self.err(root, format!("fmiVersion=\"{version}\" is not FMI 2.0")));
        }
        let me_el = root.child("ModelExchange");
        let model_exchange = match me_el {
            None => None,
            Some(me) => Some(ModelExchange {
                model_identifier: self.required(me, "modelIdentifier")?.to_string(),
                needs_completed_integrator_step: !self
                    .bool_attr(me, "completedIntegratorStepNotNeeded")?,
                can_get_and_set_fmu_state: self.bool_attr(me, "canGetAndSetFMUstate")?,
                can_serialize_fmu_state: self.bool_attr(me, "canSerializeFMUstate")?,
                provides_directional_derivative: self
                    .bool_attr(me, "providesDirectionalDerivative")?,
            }),
        };
        let cs_el = root.child("CoSimulation").or(me_el).ok_or_else(|| {
            self.err(
                root,
                "neither a Co-Simulation nor a Model Exchange FMU: no <CoSimulation> and no <ModelExchange> element".into(),
            )
        })?;
        let has_co_simulation = cs_el.name == "CoSimulation";
        let mut co_simulation = CoSimulation {
            model_identifier: self.required(cs_el, "modelIdentifier")?.to_string(),
            needs_execution_tool: self.bool_attr(cs_el, "needsExecutionTool")?,
            can_handle_variable_communication_step_size: self
                .bool_attr(cs_el, "canHandleVariableCommunicationStepSize")?,
            can_interpolate_inputs: self.bool_attr(cs_el, "canInterpolateInputs")?,
            max_output_derivative_order: match cs_el.attr("maxOutputDerivativeOrder") {
                None => 0,
                Some(v) => v.trim().parse().map_err(|_| {
                    self.err(
                        cs_el,
                        format!("maxOutputDerivativeOrder=\"{v}\" is not an integer"),
                    )
                })?,
            },
            can_run_asynchronuously: self.bool_attr(cs_el, "canRunAsynchronuously")?,
            can_be_instantiated_only_once_per_process: self
                .bool_attr(cs_el, "canBeInstantiatedOnlyOncePerProcess")?,
            can_not_use_memory_management_functions: self
                .bool_attr(cs_el, "canNotUseMemoryManagementFunctions")?,
            can_get_and_set_fmu_state: self.bool_attr(cs_el, "canGetAndSetFMUstate")?,
            can_serialize_fmu_state: self.bool_attr(cs_el, "canSerializeFMUstate")?,
            provides_directional_derivative: self
                .bool_attr(cs_el, "providesDirectionalDerivative")?,
        };
        if !has_co_simulation {
            // The master's integrator takes communication steps of any length.
            co_simulation.can_handle_variable_communication_step_size = true;
        }
        let default_experiment = self.default_experiment(root)?;
        let (units, log_categories) = names_of_units_and_categories(root);
        let mut variables = Vec::new();
        if let Some(mv) = root.child("ModelVariables") {
            for sv in mv.children_named("ScalarVariable") {
                variables.push(self.variable(sv)?);
            }
        }
        for (i, a) in variables.iter().enumerate() {
            if variables[..i].iter().any(|b| b.name == a.name) {
                return Err(Error::Xml {
                    path: self.path.clone(),
                    line: Some(a.line),
                    message: format!("variable {} is declared twice", a.name),
                });
            }
        }
        let mut outputs = Vec::new();
        if let Some(outs) = root
            .child("ModelStructure")
            .and_then(|m| m.child("Outputs"))
        {
            for u in outs.children_named("Unknown") {
                outputs.push(self.unknown_index(u, variables.len())?);
            }
        }
        let mut derivatives = Vec::new();
        if let Some(ders) = root
            .child("ModelStructure")
            .and_then(|m| m.child("Derivatives"))
        {
            for u in ders.children_named("Unknown") {
                derivatives.push(self.unknown_index(u, variables.len())?);
            }
        }
        // FMI 2.0 section 2.2.7: a derivative's <Real derivative="i"> is its state's index.
        let elements: Vec<&Element> = root
            .child("ModelVariables")
            .map(|mv| mv.children_named("ScalarVariable").collect())
            .unwrap_or_default();
        let states: Vec<usize> = derivatives
            .iter()
            .map_while(|&d| {
                let i: usize = elements
                    .get(d)?
                    .child("Real")?
                    .attr("derivative")?
                    .trim()
                    .parse()
                    .ok()?;
                (i >= 1 && i <= variables.len()).then(|| i - 1)
            })
            .collect();
        let states = if states.len() == derivatives.len() {
            states
        } else {
            Vec::new()
        };
        let number_of_event_indicators = match root.attr("numberOfEventIndicators") {
            None => 0,
            Some(v) => v.trim().parse().map_err(|_| {
                self.err(
                    root,
                    format!("numberOfEventIndicators=\"{v}\" is not an unsigned integer"),
                )
            })?,
        };
        let mut enumerations = Vec::new();
        if let Some(td) = root.child("TypeDefinitions") {
            for st in td.children_named("SimpleType") {
                let Some(en) = st.child("Enumeration") else {
                    continue;
                };
                let name = self.required(st, "name")?.to_string();
                let mut items = Vec::new();
                for it in en.children_named("Item") {
                    let iname = self.required(it, "name")?.to_string();
                    let text = self.required(it, "value")?;
                    let value = text.trim().parse::<i32>().map(i128::from).map_err(|_| {
                        self.err(
                            it,
                            format!("enumeration {name}: item {iname}: value=\"{text}\" is not an integer"),
                        )
                    })?;
                    items.push((iname, value));
                }
                enumerations.push((name, items));
            }
        }
        Ok(ModelDescription {
            fmi_version: version,
            model_name: self.required(root, "modelName")?.to_string(),
            guid: self.required(root, "guid")?.to_string(),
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
            fmi3: None,
        })
    }

    /// The 0-based variable index of a `<ModelStructure>` `<Unknown index>` (1-based there).
    fn unknown_index(&self, u: &Element, n: usize) -> Result<usize> {
        let idx = self.required(u, "index")?;
        let i: usize = idx
            .trim()
            .parse()
            .ok()
            .filter(|&i| i >= 1 && i <= n)
            .ok_or_else(|| {
                self.err(
                    u,
                    format!("<Unknown index=\"{idx}\"> is not a variable index (1..={n})"),
                )
            })?;
        Ok(i - 1)
    }

    fn variable(&self, sv: &Element) -> Result<ScalarVariable> {
        let name = self.required(sv, "name")?.to_string();
        let ctx = |m: String| self.err(sv, format!("variable {name}: {m}"));
        let vr_text = self.required(sv, "valueReference")?;
        let value_reference: u32 = vr_text.trim().parse().map_err(|_| {
            ctx(format!(
                "valueReference=\"{vr_text}\" is not an unsigned integer"
            ))
        })?;
        let text = sv.attr("causality").unwrap_or("local");
        let causality = Causality::from_name(text)
            .ok_or_else(|| ctx(format!("unknown causality \"{text}\"")))?;
        let text = sv.attr("variability").unwrap_or("continuous");
        let variability = Variability::from_name(text)
            .ok_or_else(|| ctx(format!("unknown variability \"{text}\"")))?;
        let initial = match sv.attr("initial") {
            None => None,
            Some(text) => Some(
                Initial::from_name(text)
                    .ok_or_else(|| ctx(format!("unknown initial \"{text}\"")))?,
            ),
        };
        let type_el = sv
            .children
            .iter()
            .find(|c| {
                matches!(
                    c.name.as_str(),
                    "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
                )
            })
            .ok_or_else(|| {
                ctx("no type element (Real, Integer, Boolean, String or Enumeration)".into())
            })?;
        let (ty, is_enumeration) = match type_el.name.as_str() {
            "Real" => (VarType::Real, false),
            "Integer" => (VarType::Integer, false),
            "Enumeration" => (VarType::Integer, true),
            "Boolean" => (VarType::Boolean, false),
            _ => (VarType::String, false),
        };
        let start = match type_el.attr("start") {
            None => None,
            Some(s) => match parse_value(ty, s).map_err(|m| ctx(format!("start: {m}")))? {
                // FMI 2.0 section 2.2.7: an Integer is an fmi2Integer (32 bits).
                Value::Integer(x) if i32::try_from(x).is_err() => {
                    return Err(ctx(format!(
                        "start: {x} does not fit an FMI 2.0 Integer (32 bits)"
                    )))
                }
                v => Some(v),
            },
        };
        let bound = |attr: &str| -> Result<Option<f64>> {
            match type_el.attr(attr) {
                None => Ok(None),
                Some(v) => v
                    .trim()
                    .parse::<f64>()
                    .map(Some)
                    .map_err(|_| ctx(format!("{attr}=\"{v}\" is not a number"))),
            }
        };
        Ok(ScalarVariable {
            value_reference,
            description: sv.attr("description").unwrap_or("").to_string(),
            causality,
            variability,
            initial,
            ty,
            is_enumeration,
            start,
            min: bound("min")?,
            max: bound("max")?,
            unit: type_el.attr("unit").map(str::to_string),
            declared_type: type_el.attr("declaredType").map(str::to_string),
            line: sv.line,
            fmi3: None,
            name,
        })
    }
}

/// `true`/`false`/`1`/`0` (xs:boolean).
pub fn parse_bool(s: &str) -> Option<bool> {
    match s.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

/// Parses a value of a base type from text (XML attribute or command line).
pub fn parse_value(ty: VarType, s: &str) -> std::result::Result<Value, String> {
    match ty {
        VarType::Real => s
            .trim()
            .parse::<f64>()
            .map(Value::Real)
            .map_err(|_| format!("\"{s}\" is not a Real")),
        VarType::Integer => s
            .trim()
            .parse::<i128>()
            .map(Value::Integer)
            .map_err(|_| format!("\"{s}\" is not an Integer")),
        VarType::Boolean => parse_bool(s)
            .map(Value::Boolean)
            .ok_or_else(|| format!("\"{s}\" is not a Boolean (true/false/1/0)")),
        VarType::String => Ok(Value::String(s.to_string())),
    }
}

/// The names of `<UnitDefinitions>`' units and `<LogCategories>`' categories (FMI 2.0 and 3.0).
pub(super) fn names_of_units_and_categories(root: &Element) -> (Vec<String>, Vec<String>) {
    let names = |list: &str, item: &str| -> Vec<String> {
        root.child(list)
            .map(|l| {
                l.children_named(item)
                    .filter_map(|e| e.attr("name").map(str::to_string))
                    .collect()
            })
            .unwrap_or_default()
    };
    (
        names("UnitDefinitions", "Unit"),
        names("LogCategories", "Category"),
    )
}
