//! Parameter bindings: inline and `.ssv` parameter sets, with inline or `.ssm` parameter
//! mappings.

use super::context::P;
use super::*;
use crate::error::{Error, Result};
use crate::import::model_description::{parse_value, VarType};
use crate::xmltree::{self, Element};
use std::path::PathBuf;

impl P<'_> {
    /// Every parameter of every binding, named with the binding's prefix and mapped by its
    /// ParameterMapping, in file order.
    pub(super) fn bindings(&self, pb: &Element) -> Result<Vec<SsdParameter>> {
        let mut out = Vec::new();
        for b in pb.children_named("ParameterBinding") {
            let prefix = b.attr("prefix").unwrap_or("");
            // SSP 1.0 section 5.3.5: other formats, and sources inside the component's FMU,
            // would change what is applied.
            if let Some(t) = b.attr("type") {
                if t != "application/x-ssp-parameter-set" {
                    return Err(self.err(
                        b.line,
                        format!("<ssd:ParameterBinding> type=\"{t}\" is not supported (only application/x-ssp-parameter-set)"),
                    ));
                }
            }
            if let Some(sb) = b.attr("sourceBase") {
                if sb != "SSD" {
                    return Err(self.err(
                        b.line,
                        format!("<ssd:ParameterBinding> sourceBase=\"{sb}\" is not supported (only SSD)"),
                    ));
                }
            }
            let mapping = match b.child("ParameterMapping") {
                Some(m) => Some(self.mapping(m)?),
                None => None,
            };
            let mut params = Vec::new();
            let mut origin = ParameterSetOrigin {
                path: self.path.to_path_buf(),
                line: b.line,
                source: None,
            };
            if let Some(src) = b.attr("source").filter(|s| !s.is_empty()) {
                let file = self.base.join(src.strip_prefix("file:").unwrap_or(src));
                let text = std::fs::read_to_string(&file).map_err(|e| Error::io(&file, e))?;
                let set = xmltree::parse(&text, &file)?;
                let sub = P {
                    path: &file,
                    base: self.base,
                };
                origin.source = Some(file.clone());
                sub.parameter_set(&set, &origin, &mut params)?;
            } else if let Some(set) = b
                .child("ParameterValues")
                .and_then(|v| v.child("ParameterSet"))
            {
                self.parameter_set(set, &origin, &mut params)?;
            }
            for mut prm in params {
                match &mapping {
                    // SSP 1.0 section 7: an entry maps a parameter of the source to a
                    // connector of the element (optionally transforming the value);
                    // parameters no entry names apply under their own names.
                    Some(m) if m.iter().any(|e| e.source == prm.name) => {
                        for e in m.iter().filter(|e| e.source == prm.name) {
                            let mut q = prm.clone();
                            if let Some((t, line)) = &e.xf {
                                q.value = t.apply(&prm.value).map_err(|msg| Error::Xml {
                                    path: e.path.clone(),
                                    line: Some(*line),
                                    message: format!(
                                        "MappingEntry {} -> {}: {msg}",
                                        e.source, e.target
                                    ),
                                })?;
                            }
                            q.name = format!("{prefix}{}", e.target);
                            out.push(q);
                        }
                    }
                    _ => {
                        prm.name = format!("{prefix}{}", prm.name);
                        out.push(prm);
                    }
                }
            }
        }
        Ok(out)
    }

    /// `<ssd:ParameterMapping>`: inline `<ssm:ParameterMapping>` or an `.ssm` file named by
    /// `source` (SSP 1.0 sections 5.3.6 and 7).
    pub(super) fn mapping(&self, m: &Element) -> Result<Vec<MappingEntry>> {
        if let Some(t) = m.attr("type") {
            if t != "application/x-ssp-parameter-mapping" {
                return Err(self.err(
                    m.line,
                    format!("<ssd:ParameterMapping> type=\"{t}\" is not supported (only application/x-ssp-parameter-mapping)"),
                ));
            }
        }
        if let Some(sb) = m.attr("sourceBase") {
            if sb != "SSD" {
                return Err(self.err(
                    m.line,
                    format!(
                        "<ssd:ParameterMapping> sourceBase=\"{sb}\" is not supported (only SSD)"
                    ),
                ));
            }
        }
        let owned;
        let file;
        let (sub, pm) = if let Some(src) = m.attr("source").filter(|s| !s.is_empty()) {
            file = self.base.join(src.strip_prefix("file:").unwrap_or(src));
            let text = std::fs::read_to_string(&file).map_err(|e| Error::io(&file, e))?;
            owned = xmltree::parse(&text, &file)?;
            (
                P {
                    path: &file,
                    base: self.base,
                },
                &owned,
            )
        } else {
            let pm = m.child("ParameterMapping").ok_or_else(|| {
                self.err(
                    m.line,
                    "<ssd:ParameterMapping> has neither a source nor an inline <ssm:ParameterMapping>"
                        .into(),
                )
            })?;
            (
                P {
                    path: self.path,
                    base: self.base,
                },
                pm,
            )
        };
        if pm.name != "ParameterMapping" {
            return Err(sub.err(
                pm.line,
                format!("expected <ssm:ParameterMapping>, found <{}>", pm.name),
            ));
        }
        let mut out = Vec::new();
        for e in pm.children_named("MappingEntry") {
            out.push(MappingEntry {
                source: sub.req(e, "source")?.to_string(),
                target: sub.req(e, "target")?.to_string(),
                xf: sub.transformation(e)?,
                path: sub.path.to_path_buf(),
            });
        }
        Ok(out)
    }

    pub(super) fn parameter_set(
        &self,
        set: &Element,
        origin: &ParameterSetOrigin,
        out: &mut Vec<SsdParameter>,
    ) -> Result<()> {
        if set.name != "ParameterSet" {
            return Err(self.err(
                set.line,
                format!("expected <ssv:ParameterSet>, found <{}>", set.name),
            ));
        }
        let Some(params) = set.child("Parameters") else {
            return Ok(());
        };
        for p in params.children_named("Parameter") {
            let name = self.req(p, "name")?.to_string();
            let (ty, enumeration, el) = p
                .children
                .iter()
                .find_map(|c| {
                    let (ty, en) = match c.name.as_str() {
                        "Real" => (VarType::Real, false),
                        "Integer" => (VarType::Integer, false),
                        "Enumeration" => (VarType::String, true),
                        "Boolean" => (VarType::Boolean, false),
                        "String" => (VarType::String, false),
                        "Binary" => (VarType::String, false),
                        _ => return None,
                    };
                    Some((ty, en, c))
                })
                .ok_or_else(|| {
                    self.err(
                        p.line,
                        format!("parameter {name}: no value element (ssv:Real, ...)"),
                    )
                })?;
            if el.name == "Binary" {
                return Err(self.err(
                    el.line,
                    format!("parameter {name}: ssv:Binary values are not supported"),
                ));
            }
            let text = self.req(el, "value")?;
            let v = parse_value(ty, text)
                .map_err(|m| self.err(el.line, format!("parameter {name}: {m}")))?;
            out.push(SsdParameter {
                name,
                value: ParamValue {
                    value: v,
                    enumeration,
                },
                path: self.path.to_path_buf(),
                line: p.line,
                set: origin.clone(),
            });
        }
        Ok(())
    }
}

/// One `<ssm:MappingEntry>`.
pub(super) struct MappingEntry {
    pub(super) source: String,
    pub(super) target: String,
    pub(super) xf: Option<(Transformation, usize)>,
    pub(super) path: PathBuf,
}
