//! Writing the pages: escaping, embedded data, numbers in compact form, the page frame.

use master::{Error, Result};
use std::fmt::Write;
use std::path::Path;

/// The style every page shares.
const CSS: &str = include_str!("page.css");

/// Text for HTML element content and attribute values.
pub(super) fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// A JSON data block the page's script reads with `JSON.parse`: `</` is written `<\/` so that
/// no value can close the script element.
pub(super) fn data_block(id: &str, json: &str) -> String {
    format!(
        "<script type=\"application/json\" id=\"{id}\">{}</script>\n",
        json.replace("</", "<\\/")
    )
}

/// A number as compact JSON with at most `digits` decimals (trailing zeros dropped; NaN and
/// infinities as `null`): the embedded copies are downsampled in digits as well as in rows.
pub(super) fn push_num(out: &mut String, x: f64, digits: usize) {
    if !x.is_finite() {
        out.push_str("null");
        return;
    }
    if x == x.trunc() && x.abs() < 1e15 {
        let _ = write!(out, "{}", x as i64);
        return;
    }
    let start = out.len();
    let _ = write!(out, "{x:.digits$}");
    // "1.2500" → "1.25", "-0.0000" → "0"
    if out[start..].contains('.') {
        while out.ends_with('0') {
            out.pop();
        }
        if out.ends_with('.') {
            out.pop();
        }
    }
    if &out[start..] == "-0" {
        out.truncate(start);
        out.push('0');
    }
}

/// `[x0,x1,...]` of `values` (see [`push_num`]).
pub(super) fn push_array(out: &mut String, values: &[f64], digits: usize) {
    out.push('[');
    for (i, &x) in values.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        push_num(out, x, digits);
    }
    out.push(']');
}

/// A JSON string literal.
pub(super) fn json_str(s: &str) -> String {
    serde_json::Value::String(s.to_string()).to_string()
}

/// Writes a whole page: the shared style, `body`, then the scripts (their text inline, so the
/// page is one file).
pub(super) fn write_page(path: &Path, title: &str, body: &str, scripts: &[&str]) -> Result<()> {
    let mut page = String::with_capacity(body.len() + 16_384);
    page.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    page.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
    // No request may leave the page: no favicon lookup either.
    page.push_str("<link rel=\"icon\" href=\"data:,\">\n");
    let _ = writeln!(page, "<title>{}</title>", esc(title));
    let _ = writeln!(page, "<style>\n{CSS}</style>\n</head>\n<body>");
    page.push_str(body);
    for s in scripts {
        let _ = writeln!(page, "<script>\n{s}</script>");
    }
    page.push_str("</body>\n</html>\n");
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    std::fs::write(path, page).map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_compact_and_data_cannot_close_its_script() {
        let mut s = String::new();
        push_array(&mut s, &[1.0, 0.5, -0.00001, f64::NAN, 2.123456, -3.0], 4);
        assert_eq!(s, "[1,0.5,0,null,2.1235,-3]");
        assert!(!data_block("d", "{\"a\":\"</script>\"}").contains("</script>\"}"));
        assert_eq!(esc("<a href=\"x\">&"), "&lt;a href=&quot;x&quot;&gt;&amp;");
    }
}
