//! Loading an SSP: its FMUs (with `--replace` replacements), connectors checked against
//! them, connections and parameter bindings turned into a [`SystemBuilder`].

use super::*;
use crate::error::{Error, Result};
use crate::import::model_description::{ScalarVariable, Value, VarType};
use crate::import::{unzip, Fmu, LoadOptions};
use crate::system::{SystemBuilder, Transform};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A loaded SSP: the description, its FMUs (one [`Fmu`] per distinct source, shared by the
/// components that use it) and a builder ready to build the system.
#[derive(Debug)]
pub struct LoadedSsp {
    pub ssd: Ssd,
    pub fmus: BTreeMap<String, Arc<Fmu>>,
    pub builder: SystemBuilder,
    /// Per parameter set, in the order of the sets' first ignored parameter: the names that
    /// resolve to no variable of the system and were not applied.
    pub ignored: Vec<IgnoredParameters>,
}

/// The parameters of one parameter set that name nothing of the system. SSP 1.0 section
/// 5.3.5 (the text of `ssd:ParameterBinding`): names of a parameter source that match no
/// variable of the FMU, or no hierarchical name of the system, "are ignored". A parameter set
/// may thus serve several systems; the loader applies what resolves and warns once per set.
#[derive(Clone, Debug, PartialEq)]
pub struct IgnoredParameters {
    pub set: ParameterSetOrigin,
    /// Hierarchical names (`component.variable`, or the system-level name), in file order.
    pub names: Vec<String>,
}

/// How many ignored names a warning shows (validate lists them all).
const IGNORED_SHOWN: usize = 5;

impl IgnoredParameters {
    fn group(unresolved: impl IntoIterator<Item = (ParameterSetOrigin, String)>) -> Vec<Self> {
        let mut out: Vec<IgnoredParameters> = Vec::new();
        for (set, name) in unresolved {
            match out.iter_mut().find(|g| g.set == set) {
                Some(g) => g.names.push(name),
                None => out.push(IgnoredParameters {
                    set,
                    names: vec![name],
                }),
            }
        }
        out
    }

    /// The one warning line of this set: the count and the first names.
    pub fn warning(&self) -> String {
        let n = self.names.len();
        let shown = self.names[..n.min(IGNORED_SHOWN)].join(", ");
        let more = if n > IGNORED_SHOWN { ", ..." } else { "" };
        format!(
            "{}: {n} parameter{} name{} no variable of the system and {} ignored (SSP 1.0 section 5.3.5): {shown}{more}",
            self.set,
            if n == 1 { "" } else { "s" },
            if n == 1 { "s" } else { "" },
            if n == 1 { "is" } else { "are" },
        )
    }
}

/// A system's `SystemStructure.ssd` read from a `.ssp` archive (unpacked into a temporary
/// folder that lives as long as this) or a bare `.ssd` file: the one way `simulate` and
/// `validate` open a system.
pub struct SsdFile {
    /// The SSD's text.
    pub text: String,
    /// Its path as messages show it (`X.ssp/SystemStructure.ssd`, or the `.ssd`).
    pub shown: PathBuf,
    /// The folder its `source` references are relative to.
    pub base: PathBuf,
    _unpacked: Option<tempfile::TempDir>,
}

impl SsdFile {
    /// Opens `path` (`.ssp`, unpacking at most `unpack_limit` bytes, or `.ssd`).
    pub fn open(path: &Path, unpack_limit: u64) -> Result<SsdFile> {
        let is_ssp = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
        let (ssd_path, base, shown, unpacked) = if is_ssp {
            let tmp = tempfile::Builder::new()
                .prefix("gos-ssp-")
                .tempdir()
                .map_err(|e| Error::io(std::env::temp_dir(), e))?;
            unzip(path, tmp.path(), unpack_limit)?;
            let ssd = tmp.path().join("SystemStructure.ssd");
            if !ssd.is_file() {
                return Err(Error::archive(
                    path,
                    "no SystemStructure.ssd in the SSP archive",
                ));
            }
            let base = tmp.path().to_path_buf();
            (ssd, base, path.join("SystemStructure.ssd"), Some(tmp))
        } else {
            let base = path
                .parent()
                .filter(|b| !b.as_os_str().is_empty())
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
            (path.to_path_buf(), base, path.to_path_buf(), None)
        };
        let text = std::fs::read_to_string(&ssd_path).map_err(|e| Error::io(&shown, e))?;
        Ok(SsdFile {
            text,
            shown,
            base,
            _unpacked: unpacked,
        })
    }
}

/// Loads a `.ssp` archive or a bare `.ssd` file, loads its FMUs, checks connectors and
/// connections, and returns a [`SystemBuilder`] configured from it (default experiment,
/// execution annotation, parameter bindings). Change the builder before building to override.
pub fn load(path: &Path) -> Result<LoadedSsp> {
    load_with(path, &[], &LoadOptions::default())
}

/// A component of a system run with another FMU than its SSD names (`--replace COMP=FILE.fmu`).
#[derive(Debug, Clone, PartialEq)]
pub struct Replacement {
    /// The component's (flattened) name.
    pub component: String,
    /// The FMU that takes its place.
    pub fmu: PathBuf,
}

impl std::str::FromStr for Replacement {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s.split_once('=') {
            Some((c, f)) if !c.trim().is_empty() && !f.trim().is_empty() => Ok(Replacement {
                component: c.trim().to_string(),
                fmu: PathBuf::from(f.trim()),
            }),
            _ => Err(format!("{s}: expected COMPONENT=FILE.fmu")),
        }
    }
}

/// [`load`], with some components' FMUs replaced. A replacement keeps the component's
/// connections (each connected variable must exist in the replacement: a missing one is an
/// error naming it), its connectors that the replacement has, and the parameter bindings of
/// variables it has; a binding of a variable it lacks is dropped with a warning
/// (`log::warn!`, target `"master"`). `opts` applies to the SSP archive and to every FMU.
pub fn load_with(
    path: &Path,
    replacements: &[Replacement],
    opts: &LoadOptions,
) -> Result<LoadedSsp> {
    let file = SsdFile::open(path, opts.unpack_limit)?;
    let ssd = Ssd::parse(&file.text, &file.shown, &file.base)?;
    check_replaced_components(&ssd, replacements)?;
    let mut fmus: BTreeMap<String, Arc<Fmu>> = BTreeMap::new();
    // Each component's FMU (a replaced component no longer shares its source's).
    let mut comp_fmu: BTreeMap<String, Arc<Fmu>> = BTreeMap::new();
    let mut builder = SystemBuilder::new();
    let mut unresolved: Vec<(ParameterSetOrigin, String)> = ssd
        .unresolved
        .iter()
        .map(|p| (p.set.clone(), p.name.clone()))
        .collect();
    for c in &ssd.components {
        let (fmu, kept) = match replacements.iter().find(|r| r.component == c.name) {
            Some(r) => {
                let (fmu, kept) = load_replacement(&ssd, c, r, opts)?;
                fmus.insert(r.fmu.display().to_string(), fmu.clone());
                (fmu, kept)
            }
            None => (load_source(c, &file.base, opts, &mut fmus)?, c.clone()),
        };
        comp_fmu.insert(c.name.clone(), fmu.clone());
        builder.component(&c.name, fmu.clone());
        if let Some(t) = c.implementation {
            builder.component_interface(&c.name, t);
        }
        bind_parameters(&mut builder, &kept, &fmu, &mut unresolved)?;
    }
    let ignored = IgnoredParameters::group(unresolved);
    for g in &ignored {
        log::warn!(target: "master", "{}", g.warning());
    }
    for con in &ssd.connections {
        connect(&mut builder, con, &comp_fmu, &file.shown)?;
    }
    apply_experiment(&mut builder, &ssd);
    Ok(LoadedSsp {
        ssd,
        fmus,
        builder,
        ignored,
    })
}

/// Every replaced component exists in the system.
fn check_replaced_components(ssd: &Ssd, replacements: &[Replacement]) -> Result<()> {
    for r in replacements {
        if !ssd.components.iter().any(|c| c.name == r.component) {
            return Err(Error::system(format!(
                "replacing {} by {}: the system has no component {} (components: {})",
                r.component,
                r.fmu.display(),
                r.component,
                ssd.components
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
    }
    Ok(())
}

/// The FMU replacing component `c`, and `c` with the connectors and parameter bindings the
/// replacement has (a dropped binding is a warning).
fn load_replacement(
    ssd: &Ssd,
    c: &SsdComponent,
    r: &Replacement,
    opts: &LoadOptions,
) -> Result<(Arc<Fmu>, SsdComponent)> {
    let label = format!("replacing {} by {}", r.component, r.fmu.display());
    let fmu = Fmu::load_with(&r.fmu, opts).map_err(|e| Error::system(format!("{label}: {e}")))?;
    // Every variable of this component that a connection names must exist in the
    // replacement (SSP connections name connectors, but the master accepts variables).
    let missing: Vec<&str> = ssd
        .connections
        .iter()
        .flat_map(|k| {
            [
                (k.start_element == c.name).then_some(k.start_connector.as_str()),
                (k.end_element == c.name).then_some(k.end_connector.as_str()),
            ]
        })
        .flatten()
        .filter(|v| fmu.md.variable_or_resizable(v).is_none())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    if !missing.is_empty() {
        return Err(Error::system(format!(
            "{label}: FMU {} lacks the connected variables {} of component {}",
            fmu.md.model_name,
            missing.join(", "),
            c.name
        )));
    }
    let mut kept = c.clone();
    kept.connectors
        .retain(|k| fmu.md.variable_or_resizable(&k.name).is_some());
    check_connectors(&kept, &fmu).map_err(|e| Error::system(format!("{label}: {e}")))?;
    kept.parameters.retain(|prm| {
        let has = fmu.md.variable(&prm.name).is_some();
        if !has {
            log::warn!(
                target: "master",
                "{label}: parameter binding {}.{} dropped: FMU {} has no variable {}",
                c.name, prm.name, fmu.md.model_name, prm.name
            );
        }
        has
    });
    Ok((fmu, kept))
}

/// The FMU of component `c`'s `source` (loaded once per source), its connectors checked.
fn load_source(
    c: &SsdComponent,
    base: &Path,
    opts: &LoadOptions,
    fmus: &mut BTreeMap<String, Arc<Fmu>>,
) -> Result<Arc<Fmu>> {
    let fmu = match fmus.get(&c.source) {
        Some(f) => f.clone(),
        None => {
            let src = c.source.strip_prefix("file:").unwrap_or(&c.source);
            let file = base.join(src);
            if !file.exists() {
                return Err(Error::system(format!(
                    "component {}: source \"{}\" not found ({})",
                    c.name,
                    c.source,
                    file.display()
                )));
            }
            let f = Fmu::load_with(&file, opts)
                .map_err(|e| Error::system(format!("component {}: {e}", c.name)))?;
            fmus.insert(c.source.clone(), f.clone());
            f
        }
    };
    check_connectors(c, &fmu)?;
    Ok(fmu)
}

/// Adds connection `con` to the builder: both ends exist, their units agree (SSP 1.0
/// section 5.3.4: the master does not convert units), its transformation fits their types.
fn connect(
    builder: &mut SystemBuilder,
    con: &SsdConnection,
    comp_fmu: &BTreeMap<String, Arc<Fmu>>,
    shown: &Path,
) -> Result<()> {
    let label = format!(
        "connection {}.{} -> {}.{} (line {})",
        con.start_element, con.start_connector, con.end_element, con.end_connector, con.line
    );
    let end = |el: &str, conn: &str| -> Result<(ScalarVariable, Arc<Fmu>)> {
        let fmu = comp_fmu
            .get(el)
            .ok_or_else(|| Error::system(format!("{label}: unknown component \"{el}\"")))?;
        let v = fmu.md.variable_or_resizable(conn).ok_or_else(|| {
            Error::system(format!(
                "{label}: component {el} has no variable \"{conn}\""
            ))
        })?;
        Ok((v.clone(), fmu.clone()))
    };
    let (sv, sf) = end(&con.start_element, &con.start_connector)?;
    let (ev, ef) = end(&con.end_element, &con.end_connector)?;
    if let (Some(a), Some(b)) = (&sv.unit, &ev.unit) {
        if a != b && !con.suppress_unit_conversion {
            return Err(Error::Xml {
                path: shown.to_path_buf(),
                line: Some(con.line),
                message: format!(
                    "{label}: the units differ ({a} and {b}); unit conversion is not supported (with suppressUnitConversion=\"true\" the values pass unconverted, a LinearTransformation can convert them)"
                ),
            });
        }
    }
    let (sc, sn, ec, en) = (
        &con.start_element,
        &con.start_connector,
        &con.end_element,
        &con.end_connector,
    );
    match &con.transformation {
        None => {
            builder.connect(sc, sn, ec, en);
        }
        Some((t, line)) => {
            let resolved =
                resolve_transformation(t, (&sv, &sf), (&ev, &ef)).map_err(|m| Error::Xml {
                    path: shown.to_path_buf(),
                    line: Some(*line),
                    message: format!("{label}: {}: {m}", t.element()),
                })?;
            builder.connect_with(sc, sn, ec, en, resolved);
        }
    }
    Ok(())
}

/// The system's DefaultExperiment and execution annotation as the builder's defaults.
fn apply_experiment(builder: &mut SystemBuilder, ssd: &Ssd) {
    if let Some(t) = ssd.start_time {
        builder.start_time(t);
    }
    if let Some(t) = ssd.stop_time {
        builder.stop_time(t);
    }
    if let Some(h) = ssd.execution.step_size {
        builder.step_size(h);
    }
    if let Some(a) = &ssd.execution.algorithm {
        builder.algorithm(a.clone());
    }
    if let Some(o) = &ssd.execution.order {
        builder.order(o.clone());
    }
}

/// The engine's form of a connection's transformation, checked against the types of the
/// variables it connects (SSP 1.0 section 5.6.2: LinearTransformation for Real connectors,
/// each mapping for its own type; Enumeration items are looked up by name in each FMU's
/// enumeration type).
fn resolve_transformation(
    t: &Transformation,
    (sv, sf): (&ScalarVariable, &Fmu),
    (ev, ef): (&ScalarVariable, &Fmu),
) -> std::result::Result<Transform, String> {
    let need = |ty: VarType, enumeration: bool| -> std::result::Result<(), String> {
        for v in [sv, ev] {
            if v.ty != ty || v.is_enumeration != enumeration {
                return Err(format!(
                    "applies to {} connectors, but {} is {}",
                    if enumeration {
                        "Enumeration"
                    } else {
                        ty.name()
                    },
                    v.name,
                    if v.is_enumeration {
                        "Enumeration"
                    } else {
                        v.ty.name()
                    }
                ));
            }
        }
        Ok(())
    };
    Ok(match t {
        Transformation::Linear { factor, offset } => {
            need(VarType::Real, false)?;
            Transform::Linear {
                factor: *factor,
                offset: *offset,
            }
        }
        Transformation::Boolean(m) => {
            need(VarType::Boolean, false)?;
            Transform::BooleanMap(m.clone())
        }
        Transformation::Integer(m) => {
            need(VarType::Integer, false)?;
            Transform::IntegerMap(m.clone())
        }
        Transformation::Enumeration(m) => {
            need(VarType::Integer, true)?;
            let items = |v: &ScalarVariable, f: &Fmu| {
                f.md.enumeration_items(v).map(<[_]>::to_vec).ok_or_else(|| {
                    format!(
                        "{} has no enumeration type \"{}\" in its model description",
                        v.name,
                        v.declared_type.as_deref().unwrap_or("")
                    )
                })
            };
            let (si, ei) = (items(sv, sf)?, items(ev, ef)?);
            let value = |items: &[(String, i128)], v: &ScalarVariable, name: &str| {
                items
                    .iter()
                    .find(|(n, _)| n == name)
                    .map(|x| x.1)
                    .ok_or_else(|| {
                        format!(
                            "\"{name}\" is not an item of {}'s enumeration {}",
                            v.name,
                            v.declared_type.as_deref().unwrap_or("")
                        )
                    })
            };
            let mut out = Vec::new();
            for (a, b) in m {
                out.push((value(&si, sv, a)?, value(&ei, ev, b)?));
            }
            Transform::IntegerMap(out)
        }
    })
}

/// Sets a component's parameter bindings on the builder (enumeration items by name). A name
/// the FMU has no variable of goes to `unresolved` as `component.name` (SSP 1.0 section
/// 5.3.5: ignored).
fn bind_parameters(
    builder: &mut SystemBuilder,
    c: &SsdComponent,
    fmu: &Fmu,
    unresolved: &mut Vec<(ParameterSetOrigin, String)>,
) -> Result<()> {
    for prm in &c.parameters {
        let at = |m: String| Error::Xml {
            path: prm.path.clone(),
            line: Some(prm.line),
            message: format!("component {}: parameter {}: {m}", c.name, prm.name),
        };
        let Some(var) = fmu.md.variable(&prm.name) else {
            unresolved.push((prm.set.clone(), format!("{}.{}", c.name, prm.name)));
            continue;
        };
        let value = if prm.value.enumeration {
            let Value::String(item) = &prm.value.value else {
                unreachable!("enumeration values are item names")
            };
            let items = fmu
                .md
                .enumeration_items(var)
                .filter(|_| var.is_enumeration)
                .ok_or_else(|| {
                    at("an ssv:Enumeration value needs an Enumeration variable".into())
                })?;
            Value::Integer(
                items
                    .iter()
                    .find(|(n, _)| n == item)
                    .ok_or_else(|| {
                        at(format!(
                            "\"{item}\" is not an item of enumeration {}",
                            var.declared_type.as_deref().unwrap_or("")
                        ))
                    })?
                    .1,
            )
        } else {
            prm.value.value.clone()
        };
        builder.set(&c.name, &prm.name, value);
    }
    Ok(())
}

fn check_connectors(c: &SsdComponent, fmu: &Fmu) -> Result<()> {
    for con in &c.connectors {
        let v = fmu.md.variable_or_resizable(&con.name).ok_or_else(|| {
            Error::system(format!(
                "component {}: connector {} is not a variable of FMU {}",
                c.name, con.name, fmu.md.model_name
            ))
        })?;
        if !con.kind.fits(v.causality) {
            return Err(Error::system(format!(
                "component {}: connector {} has kind {} but the FMU variable has causality {}",
                c.name,
                con.name,
                con.kind.name(),
                v.causality.name()
            )));
        }
        if let Some(t) = con.ty {
            if t != v.ty {
                return Err(Error::system(format!(
                    "component {}: connector {} has type {} but the FMU variable is {}",
                    c.name,
                    con.name,
                    t.name(),
                    v.ty.name()
                )));
            }
        }
    }
    Ok(())
}
