//! The `fmuResourceLocation` of `fmi2Instantiate` as a local path.

use std::path::PathBuf;

fn percent_decode(s: &str) -> Vec<u8> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            let hex = |c: u8| (c as char).to_digit(16);
            if let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2])) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    out
}

/// `file:///abs`, `file://localhost/abs` and `file:/abs` → `/abs` (percent-decoded); anything
/// else → `None` (a model that needs resources reports that itself).
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(r) = rest.strip_prefix("//") {
        // Authority: empty or localhost.
        let slash = r.find('/')?;
        let (host, p) = r.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        p
    } else if rest.starts_with('/') {
        rest
    } else {
        return None;
    };
    let bytes = percent_decode(path);
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        Some(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
    }
    #[cfg(not(unix))]
    {
        Some(PathBuf::from(String::from_utf8_lossy(&bytes).into_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris() {
        let p = |s: &str| resource_path(s).map(|p| p.to_string_lossy().into_owned());
        assert_eq!(
            p("file:///tmp/a%20b/resources").as_deref(),
            Some("/tmp/a b/resources")
        );
        assert_eq!(p("file:/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(p("file://localhost/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(
            p("file:///tmp/100%"),
            Some("/tmp/100%".into()),
            "a stray % is kept"
        );
        assert_eq!(p("file:///tmp/%e2%82%ac").as_deref(), Some("/tmp/€"));
        assert_eq!(p("file://server/share"), None);
        assert_eq!(p("http://x/y"), None);
        assert_eq!(p("relative/path"), None);
        assert_eq!(p(""), None);
    }
}
