//! Resolution of the URI references in `source` attributes to file paths.
//!
//! SSP resolves relative references against the SSD's own URI, so `resources/x.fmu` is the
//! file `resources/x.fmu` beside the SSD. Percent escapes are decoded (`my%20plant.fmu`), and
//! `file:` URIs are accepted for files elsewhere; other schemes (`http:`) and fragments are not.

use std::path::{Component, Path, PathBuf};

/// Resolves `uri` against `base_dir`. With `root`, the result must stay inside `root` (an
/// unpacked archive). The error is a message for the caller to place.
pub(crate) fn resolve(uri: &str, base_dir: &Path, root: Option<&Path>) -> Result<PathBuf, String> {
    let uri = uri.trim();
    if uri.is_empty() {
        return Err("is empty".into());
    }
    if uri.contains('#') {
        return Err(format!(
            "\"{uri}\" has a fragment (#...); references into other SSPs are not supported yet"
        ));
    }
    let path = match scheme(uri) {
        Some(s) if s.eq_ignore_ascii_case("file") => {
            let rest = &uri[s.len() + 1..];
            let rest = if let Some(after) = rest.strip_prefix("//") {
                // file://host/path: only an empty host or localhost name this machine.
                let slash = after.find('/').unwrap_or(after.len());
                let host = &after[..slash];
                if !host.is_empty() && !host.eq_ignore_ascii_case("localhost") {
                    return Err(format!("\"{uri}\" names another host"));
                }
                &after[slash..]
            } else {
                rest
            };
            PathBuf::from(decode(rest).ok_or_else(|| format!("\"{uri}\" has an invalid percent escape"))?)
        }
        Some(s) => {
            return Err(format!(
                "\"{uri}\": the URI scheme \"{s}:\" is not supported (use a relative path)"
            ));
        }
        None => {
            let decoded = decode(uri).ok_or_else(|| format!("\"{uri}\" has an invalid percent escape"))?;
            base_dir.join(decoded)
        }
    };
    let path = normalize(&path);
    if let Some(root) = root
        && !path.starts_with(normalize(root))
    {
        return Err(format!("\"{uri}\" points outside the SSP archive"));
    }
    Ok(path)
}

/// The scheme of an absolute URI (`file` in `file:/x`), if any. A single letter before `:` is
/// a Windows drive, not a scheme.
fn scheme(uri: &str) -> Option<&str> {
    let colon = uri.find(':')?;
    let s = &uri[..colon];
    let valid = s.len() > 1
        && s.starts_with(|c: char| c.is_ascii_alphabetic())
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.'));
    valid.then_some(s)
}

/// Decodes `%XX` escapes; `None` for a broken escape or a result that is not UTF-8.
fn decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Removes `.` and resolves `..` lexically (without touching the file system).
pub(crate) fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => match out.components().next_back() {
                Some(Component::Normal(_)) => {
                    out.pop();
                }
                // `/..` is `/`; a leading `..` (or `../..`) stays
                Some(Component::RootDir | Component::Prefix(_)) => {}
                _ => out.push(".."),
            },
            other => out.push(other.as_os_str()),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leading_parent_components_are_kept() {
        assert_eq!(normalize(Path::new("../../dist/a.fmu")), Path::new("../../dist/a.fmu"));
        assert_eq!(normalize(Path::new("a/../../b")), Path::new("../b"));
        assert_eq!(normalize(Path::new("/../a")), Path::new("/a"));
        assert_eq!(
            resolve("../../dist/fmu/path.fmu", Path::new(""), None).unwrap(),
            Path::new("../../dist/fmu/path.fmu")
        );
    }

    #[test]
    fn relative_escaped_and_file_uris() {
        let base = Path::new("/m/sys");
        assert_eq!(
            resolve("resources/a.fmu", base, None).unwrap(),
            Path::new("/m/sys/resources/a.fmu")
        );
        assert_eq!(
            resolve("./r/my%20plant.fmu", base, None).unwrap(),
            Path::new("/m/sys/r/my plant.fmu")
        );
        assert_eq!(
            resolve("../fmus/a.fmu", base, None).unwrap(),
            Path::new("/m/fmus/a.fmu")
        );
        assert_eq!(
            resolve("file:///opt/a.fmu", base, None).unwrap(),
            Path::new("/opt/a.fmu")
        );
        assert_eq!(resolve("file:/opt/a.fmu", base, None).unwrap(), Path::new("/opt/a.fmu"));
        assert_eq!(
            resolve("file://localhost/opt/a.fmu", base, None).unwrap(),
            Path::new("/opt/a.fmu")
        );
        assert!(resolve("http://x/a.fmu", base, None).unwrap_err().contains("\"http:\""));
        assert!(resolve("a.ssp#v.ssd", base, None).unwrap_err().contains("fragment"));
        assert!(resolve("a%zz.fmu", base, None).unwrap_err().contains("percent"));
        assert!(resolve("../x.fmu", base, Some(base)).unwrap_err().contains("outside"));
        assert!(resolve("resources/../x.fmu", base, Some(base)).is_ok());
    }
}
