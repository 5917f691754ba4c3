//! fmuResourceLocation: the `file` URI of the unzipped `resources/` directory (RFC 8089 /
//! RFC 3986), in every form importers send: `file:/p`, `file:///p`, `file:////p` (four
//! slashes, from fmucontainer and OMSimulator), `file://localhost/p`, percent escapes, with or
//! without a trailing slash. A plain absolute path is accepted too.

use std::path::PathBuf;

/// Decodes `%XX` escapes into bytes; a `%` not followed by two hex digits stays as it is.
pub fn percent_decode(s: &str) -> Vec<u8> {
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

#[cfg(unix)]
fn path_from_bytes(bytes: Vec<u8>) -> PathBuf {
    use std::os::unix::ffi::OsStringExt;
    PathBuf::from(std::ffi::OsString::from_vec(bytes))
}

#[cfg(not(unix))]
fn path_from_bytes(bytes: Vec<u8>) -> PathBuf {
    PathBuf::from(String::from_utf8_lossy(&bytes).into_owned())
}

/// The local directory a resource URI names. Errors name the URI and what is wrong with it.
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, String> {
    let uri = uri.trim();
    if uri.is_empty() {
        return Err("empty resource location".to_string());
    }
    let path = if uri.len() >= 5 && uri[..5].eq_ignore_ascii_case("file:") {
        let rest = &uri[5..];
        if let Some(after) = rest.strip_prefix("//") {
            // Authority up to the next '/': empty or localhost are the local machine.
            let (host, path) = match after.find('/') {
                Some(i) => (&after[..i], &after[i..]),
                None => (after, "/"),
            };
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(format!("resource location '{uri}' names the remote host '{host}'; only local files are supported"));
            }
            path
        } else if rest.starts_with('/') {
            rest
        } else {
            return Err(format!("resource location '{uri}' is not an absolute file URI"));
        }
    } else if uri.starts_with('/') {
        uri
    } else {
        return Err(format!("resource location '{uri}' is not a file URI (file:///...)"));
    };
    let mut bytes = percent_decode(path);
    // Collapse the extra leading slashes of the four-slash form, and drop trailing slashes.
    while bytes.len() > 1 && bytes[0] == b'/' && bytes[1] == b'/' {
        bytes.remove(0);
    }
    while bytes.len() > 1 && bytes.last() == Some(&b'/') {
        bytes.pop();
    }
    Ok(path_from_bytes(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_form_gives_the_same_directory() {
        let want = PathBuf::from("/tmp/my fmu/resources");
        for uri in [
            "file:/tmp/my%20fmu/resources",
            "file:///tmp/my%20fmu/resources",
            "file:///tmp/my%20fmu/resources/",
            "file:////tmp/my%20fmu/resources",
            "file:////tmp/my%20fmu/resources/",
            "file://localhost/tmp/my%20fmu/resources",
            "FILE://LocalHost/tmp/my%20fmu/resources/",
            "file:///tmp/my fmu/resources",
            "/tmp/my fmu/resources/",
        ] {
            assert_eq!(resource_dir_from_uri(uri).unwrap(), want, "{uri}");
        }
    }

    #[test]
    fn escapes_and_non_ascii() {
        assert_eq!(
            resource_dir_from_uri("file:///a/%C3%A9t%C3%A9/%25x").unwrap(),
            PathBuf::from("/a/été/%x")
        );
        assert_eq!(resource_dir_from_uri("file:///a/100%/b").unwrap(), PathBuf::from("/a/100%/b"));
        assert_eq!(resource_dir_from_uri("file:///a/%2").unwrap(), PathBuf::from("/a/%2"));
        assert_eq!(resource_dir_from_uri("file:///").unwrap(), PathBuf::from("/"));
    }

    #[test]
    fn bad_forms_are_refused_with_a_reason() {
        for uri in ["", "http://x/y", "file://server/share", "file:relative/dir", "relative/dir"] {
            let e = resource_dir_from_uri(uri).unwrap_err();
            assert!(!e.is_empty(), "{uri}");
        }
        assert!(resource_dir_from_uri("file://server/share").unwrap_err().contains("server"));
    }
}
