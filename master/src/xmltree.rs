//! A small element tree built from quick-xml events. The model description and SSD parsers
//! walk it; namespace prefixes are dropped from element and attribute names (vendor tools and
//! SSP files use various prefixes) and `xmlns` declarations are skipped, so both parsers are
//! lenient about everything they do not look at.

use crate::error::{Error, Result};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::path::Path;

/// One XML element: local name, attributes (local names), children, line of its start tag.
#[derive(Debug, Clone)]
pub struct Element {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Element>,
    pub line: usize,
}

impl Element {
    /// An attribute by local name.
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// The first child element with this local name.
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    /// All child elements with this local name.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }
}

fn local(name: &str) -> String {
    match name.rfind(':') {
        Some(i) => name[i + 1..].to_string(),
        None => name.to_string(),
    }
}

/// Deepest element nesting accepted. Real model descriptions and SSDs nest a handful of
/// levels; a bound keeps a hostile file from exhausting the stack (the tree is dropped
/// recursively).
pub const MAX_DEPTH: usize = 256;

/// Line numbers of byte positions that only move forward: counting from the previous position
/// keeps a whole parse linear in the text's length.
struct Lines<'t> {
    text: &'t [u8],
    pos: usize,
    line: usize,
}

impl<'t> Lines<'t> {
    fn new(text: &'t str) -> Self {
        Lines {
            text: text.as_bytes(),
            pos: 0,
            line: 1,
        }
    }

    fn at(&mut self, pos: usize) -> usize {
        let pos = pos.min(self.text.len());
        if pos < self.pos {
            // Not expected (positions are monotonic), but stay correct.
            self.pos = 0;
            self.line = 1;
        }
        self.line += self.text[self.pos..pos]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        self.pos = pos;
        self.line
    }
}

fn element(e: &BytesStart, line: usize, path: &Path) -> Result<Element> {
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| Error::Xml {
            path: path.to_path_buf(),
            line: Some(line),
            message: format!("malformed attribute: {err}"),
        })?;
        let key = a.key.as_ref();
        if key == "xmlns" || key.starts_with("xmlns:") {
            continue;
        }
        let value = a
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|err| Error::Xml {
                path: path.to_path_buf(),
                line: Some(line),
                message: format!("attribute {}: {err}", local(key)),
            })?;
        attrs.push((local(key), value.into_owned()));
    }
    Ok(Element {
        name: local(e.name().as_ref()),
        attrs,
        children: Vec::new(),
        line,
    })
}

/// Parses a whole document and returns its root element. `path` is only used in errors.
pub fn parse(text: &str, path: &Path) -> Result<Element> {
    let mut reader = Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    let mut lines = Lines::new(text);
    let err = |line: usize, message: String| Error::Xml {
        path: path.to_path_buf(),
        line: Some(line),
        message,
    };
    loop {
        let start = reader.buffer_position() as usize;
        let ev = reader.read_event().map_err(|e| {
            err(
                lines.at(reader.error_position() as usize),
                format!("malformed XML: {e}"),
            )
        })?;
        match ev {
            Event::Start(e) => {
                let line = lines.at(start);
                if root.is_some() {
                    return Err(err(line, "content after the root element".into()));
                }
                if stack.len() >= MAX_DEPTH {
                    return Err(err(
                        line,
                        format!("elements nested deeper than {MAX_DEPTH} levels"),
                    ));
                }
                stack.push(element(&e, line, path)?);
            }
            Event::Empty(e) => {
                let line = lines.at(start);
                if root.is_some() {
                    return Err(err(line, "content after the root element".into()));
                }
                let el = element(&e, line, path)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::End(_) => {
                let el = stack.pop().expect("quick-xml checks end names");
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !stack.is_empty() {
        return Err(err(
            lines.at(text.len()),
            format!(
                "malformed XML: element <{}> is not closed",
                stack.last().unwrap().name
            ),
        ));
    }
    root.ok_or_else(|| err(1, "no root element".into()))
}
