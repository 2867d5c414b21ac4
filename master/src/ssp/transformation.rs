//! Reading transformations: the linear or mapping transformation child of a Connection or
//! MappingEntry.

use super::context::P;
use super::Transformation;
use crate::error::Result;
use crate::xmltree::Element;

impl P<'_> {
    /// The transformation child of a Connection or MappingEntry, if any.
    pub(super) fn transformation(&self, el: &Element) -> Result<Option<(Transformation, usize)>> {
        let mut found = None;
        for t in &el.children {
            let x = match t.name.as_str() {
                "LinearTransformation" => Transformation::Linear {
                    factor: self.f64_attr(t, "factor")?.unwrap_or(1.0),
                    offset: self.f64_attr(t, "offset")?.unwrap_or(0.0),
                },
                "BooleanMappingTransformation" => {
                    Transformation::Boolean(self.map_entries(t, |s| {
                        crate::import::model_description::parse_bool(s).ok_or("not a Boolean")
                    })?)
                }
                "IntegerMappingTransformation" => {
                    Transformation::Integer(self.map_entries(t, |s| {
                        s.trim().parse::<i128>().map_err(|_| "not an Integer")
                    })?)
                }
                "EnumerationMappingTransformation" => {
                    Transformation::Enumeration(self.map_entries(t, |s| Ok(s.to_string()))?)
                }
                _ => continue,
            };
            if found.is_some() {
                return Err(self.err(
                    t.line,
                    format!("<{}> has more than one transformation", el.name),
                ));
            }
            if let Transformation::Linear { factor, offset } = x {
                if !(factor.is_finite() && offset.is_finite()) {
                    return Err(self.err(
                        t.line,
                        format!(
                            "LinearTransformation factor={factor} offset={offset} must be finite"
                        ),
                    ));
                }
            }
            found = Some((x, t.line));
        }
        Ok(found)
    }

    pub(super) fn map_entries<T: PartialEq>(
        &self,
        t: &Element,
        parse: impl Fn(&str) -> std::result::Result<T, &'static str>,
    ) -> Result<Vec<(T, T)>> {
        let mut out: Vec<(T, T)> = Vec::new();
        for e in t.children_named("MapEntry") {
            let side = |name: &str| -> Result<T> {
                let text = self.req(e, name)?;
                parse(text).map_err(|m| {
                    self.err(
                        e.line,
                        format!("{}: MapEntry {name}=\"{text}\" is {m}", t.name),
                    )
                })
            };
            let (s, v) = (side("source")?, side("target")?);
            if out.iter().any(|(x, _)| *x == s) {
                return Err(self.err(
                    e.line,
                    format!("{}: two MapEntry elements for the same source", t.name),
                ));
            }
            out.push((s, v));
        }
        Ok(out)
    }
}
