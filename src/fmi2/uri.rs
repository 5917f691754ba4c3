//! fmuResourceLocation: the `file` URI of the unzipped `resources/` directory (RFC 8089 /
//! RFC 3986), in every form importers send: `file:/p`, `file:///p`, `file:////p` (four
//! slashes, from fmucontainer and OMSimulator), `file://localhost/p`, percent escapes, with or
//! without a trailing slash. A plain absolute path is accepted too.
//!
//! On Windows the same URIs carry a drive letter (`file:///C:/dir/resources`, the path is then
//! `C:/dir/resources`) or name a share (`file://server/share/dir` and `file:////server/share/dir`
//! are the UNC path `\\server\share\dir`). The decoding is a pure function of the URI and the
//! [`PathStyle`], so both styles are tested on every platform; [`PathStyle::HOST`] picks the
//! one the library was built for.

use std::path::PathBuf;

/// How a decoded URI path becomes a local path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathStyle {
    /// One tree from `/`; a URI naming another host is refused.
    Unix,
    /// Drive letters (`C:/...`) and UNC shares (`\\server\share\...`).
    Windows,
}

impl PathStyle {
    /// The style of the platform this library was built for.
    pub const HOST: PathStyle = if cfg!(windows) { PathStyle::Windows } else { PathStyle::Unix };
}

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

/// Whether `b` starts with a drive letter and a colon (`C:`; the old `C|` form too), followed
/// by the end or a separator.
fn starts_with_drive(b: &[u8]) -> bool {
    b.len() >= 2
        && b[0].is_ascii_alphabetic()
        && (b[1] == b':' || b[1] == b'|')
        && (b.len() == 2 || b[2] == b'/' || b[2] == b'\\')
}

/// Drops trailing separators, keeping the root (`/`, `C:/`).
fn trim_trailing_separators(bytes: &mut Vec<u8>) {
    while bytes.len() > 1 && matches!(bytes.last(), Some(b'/' | b'\\')) {
        if bytes.len() == 3 && starts_with_drive(bytes) {
            break;
        }
        bytes.pop();
    }
}

/// `C:/dir`, `C:` given as `C:/`, `C|/dir` as `C:/dir`.
fn drive_path(mut bytes: Vec<u8>) -> Vec<u8> {
    bytes[1] = b':';
    if bytes.len() == 2 {
        bytes.push(b'/');
    }
    trim_trailing_separators(&mut bytes);
    bytes
}

/// `\\server\share\dir` from `server` and `/share/dir` (already decoded).
fn unc_path(host: &[u8], path: &[u8]) -> Vec<u8> {
    let mut out = b"\\\\".to_vec();
    out.extend_from_slice(host);
    out.extend(path.iter().map(|&c| if c == b'/' { b'\\' } else { c }));
    trim_trailing_separators(&mut out);
    out
}

/// The decoded local path (bytes) a resource URI names, in `style`. Errors name the URI and
/// what is wrong with it.
pub fn decode_resource_uri(uri: &str, style: PathStyle) -> Result<Vec<u8>, String> {
    let uri = uri.trim();
    if uri.is_empty() {
        return Err("empty resource location".to_string());
    }
    let windows = style == PathStyle::Windows;
    let path = if uri.len() >= 5 && uri[..5].eq_ignore_ascii_case("file:") {
        let rest = &uri[5..];
        if let Some(after) = rest.strip_prefix("//") {
            // Authority up to the next '/': empty or localhost are the local machine.
            let (host, path) = match after.find('/') {
                Some(i) => (&after[..i], &after[i..]),
                None => (after, "/"),
            };
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                if windows && !host.contains(['\\', ':', '@']) {
                    return Ok(unc_path(&percent_decode(host), &percent_decode(path)));
                }
                return Err(format!("resource location '{uri}' names the remote host '{host}'; only local files are supported"));
            }
            path
        } else if rest.starts_with('/') {
            rest
        } else if windows && starts_with_drive(rest.as_bytes()) {
            // file:C:/dir (no slashes at all), seen from some Windows tools.
            return Ok(drive_path(percent_decode(rest)));
        } else {
            return Err(format!("resource location '{uri}' is not an absolute file URI"));
        }
    } else if uri.starts_with('/') {
        uri
    } else if windows && (starts_with_drive(uri.as_bytes()) || uri.starts_with("\\\\")) {
        // A plain Windows path: C:\dir, C:/dir or \\server\share.
        let mut bytes = uri.as_bytes().to_vec();
        trim_trailing_separators(&mut bytes);
        return Ok(bytes);
    } else {
        return Err(format!("resource location '{uri}' is not a file URI (file:///...)"));
    };
    let mut bytes = percent_decode(path);
    let slashes = bytes.iter().take_while(|&&c| c == b'/').count();
    if windows {
        // file:///C:/dir and file:////C:/dir: the path after the slashes is the drive's.
        if starts_with_drive(&bytes[slashes..]) {
            return Ok(drive_path(bytes.split_off(slashes)));
        }
        // file:////server/share (the authority inside the path): a UNC share.
        if slashes >= 2 && bytes.len() > slashes {
            let rest = bytes.split_off(slashes);
            let end = rest.iter().position(|&c| c == b'/').unwrap_or(rest.len());
            return Ok(unc_path(&rest[..end], &rest[end..]));
        }
    }
    // Collapse the extra leading slashes of the four-slash form, and drop trailing slashes.
    if slashes > 1 {
        bytes.drain(..slashes - 1);
    }
    trim_trailing_separators(&mut bytes);
    Ok(bytes)
}

/// The local directory a resource URI names on this platform ([`PathStyle::HOST`]).
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, String> {
    decode_resource_uri(uri, PathStyle::HOST).map(path_from_bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unix(uri: &str) -> String {
        String::from_utf8(decode_resource_uri(uri, PathStyle::Unix).unwrap()).unwrap()
    }

    fn win(uri: &str) -> String {
        String::from_utf8(decode_resource_uri(uri, PathStyle::Windows).unwrap()).unwrap()
    }

    #[test]
    fn every_form_gives_the_same_directory() {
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
            assert_eq!(unix(uri), "/tmp/my fmu/resources", "{uri}");
        }
    }

    #[test]
    fn the_host_style_is_the_one_of_the_build() {
        assert_eq!(PathStyle::HOST == PathStyle::Windows, cfg!(windows));
        #[cfg(unix)]
        assert_eq!(
            resource_dir_from_uri("file:///tmp/my%20fmu/resources/").unwrap(),
            PathBuf::from("/tmp/my fmu/resources")
        );
        #[cfg(windows)]
        assert_eq!(
            resource_dir_from_uri("file:///C:/my%20fmu/resources/").unwrap(),
            PathBuf::from("C:/my fmu/resources")
        );
    }

    #[test]
    fn escapes_and_non_ascii() {
        assert_eq!(unix("file:///a/%C3%A9t%C3%A9/%25x"), "/a/été/%x");
        assert_eq!(unix("file:///a/100%/b"), "/a/100%/b");
        assert_eq!(unix("file:///a/%2"), "/a/%2");
        assert_eq!(unix("file:///"), "/");
        assert_eq!(win("file:///C:/a/%C3%A9t%C3%A9/%25x"), "C:/a/été/%x");
    }

    #[test]
    fn windows_drive_letters_lose_the_leading_slash() {
        for uri in [
            "file:///C:/path/resources",
            "file:///C:/path/resources/",
            "file:////C:/path/resources",
            "file://localhost/C:/path/resources",
            "file:/C:/path/resources",
            "file:C:/path/resources",
            "file:///C|/path/resources",
            "file:///C%3A/path/resources",
            "C:/path/resources/",
        ] {
            assert_eq!(win(uri), "C:/path/resources", "{uri}");
        }
        assert_eq!(win("file:///Z:/tmp/my%20fmu/resources"), "Z:/tmp/my fmu/resources");
        assert_eq!(win("file:///c:/"), "c:/");
        assert_eq!(win("file:///D:"), "D:/");
        assert_eq!(win("C:\\path\\resources\\"), "C:\\path\\resources");
        // On Unix a drive letter is only a directory name.
        assert_eq!(unix("file:///C:/path/resources"), "/C:/path/resources");
    }

    #[test]
    fn windows_shares_become_unc_paths() {
        for uri in [
            "file://server/share/dir/resources",
            "file://server/share/dir/resources/",
            "file:////server/share/dir/resources",
            "file://///server/share/dir/resources",
            "\\\\server\\share\\dir\\resources",
        ] {
            assert_eq!(win(uri), "\\\\server\\share\\dir\\resources", "{uri}");
        }
        assert_eq!(win("file://server/my%20share/r%C3%A9s"), "\\\\server\\my share\\rés");
        assert_eq!(win("file://server"), "\\\\server");
        // Local paths keep Unix style without a drive (the current drive's root).
        assert_eq!(win("file:///tmp/resources"), "/tmp/resources");
    }

    #[test]
    fn bad_forms_are_refused_with_a_reason() {
        for style in [PathStyle::Unix, PathStyle::Windows] {
            for uri in ["", "  ", "http://x/y", "file:relative/dir", "relative/dir", "C"] {
                let e = decode_resource_uri(uri, style).unwrap_err();
                assert!(!e.is_empty(), "{uri}");
            }
        }
        let e = decode_resource_uri("file://server/share", PathStyle::Unix).unwrap_err();
        assert!(e.contains("server"), "{e}");
        assert!(decode_resource_uri("C:/dir", PathStyle::Unix).is_err());
        assert!(decode_resource_uri("file://user@server/x", PathStyle::Windows).is_err());
    }
}
