//! The parser's context: the file being read, where its sources are resolved, and how its
//! errors and attributes read.

use crate::error::{Error, Result};
use crate::xmltree::Element;
use std::path::Path;

/// What every part of the parser reads with: the SSD file (named in errors) and its folder.
pub(super) struct P<'a> {
    pub(super) path: &'a Path,
    /// Where `.ssv` and `.ssm` sources are resolved.
    pub(super) base: &'a Path,
}

impl P<'_> {
    pub(super) fn err(&self, line: usize, message: String) -> Error {
        Error::Xml {
            path: self.path.to_path_buf(),
            line: Some(line),
            message,
        }
    }

    pub(super) fn req<'e>(&self, el: &'e Element, name: &str) -> Result<&'e str> {
        el.attr(name)
            .ok_or_else(|| self.err(el.line, format!("<{}> has no attribute {name}", el.name)))
    }

    pub(super) fn f64_attr(&self, el: &Element, name: &str) -> Result<Option<f64>> {
        match el.attr(name) {
            None => Ok(None),
            Some(v) => v.trim().parse().map(Some).map_err(|_| {
                self.err(
                    el.line,
                    format!("<{}> {name}=\"{v}\" is not a number", el.name),
                )
            }),
        }
    }
}

/// A system's name in messages: its prefix without the trailing dot, `(top level)` for the
/// top-level system.
pub(super) fn prefix_name(prefix: &str) -> String {
    if prefix.is_empty() {
        "(top level)".to_string()
    } else {
        prefix.trim_end_matches('.').to_string()
    }
}
