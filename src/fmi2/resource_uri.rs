//! fmuResourceLocation, the `file:` URI of the FMU's resources folder, as a path on this system.
//!
//! The syntax is RFC 8089 (The "file" URI Scheme) with the nonstandard forms of its Appendix E
//! that importers really pass, Windows ones above all:
//!
//! * `file:///tmp/x`, `file:/tmp/x`, `file://localhost/tmp/x` (RFC 8089 section 2): `/tmp/x` on
//!   Unix, `\tmp\x` on Windows.
//! * `file:///C:/x`, `file:/C:/x`, `file://localhost/C:/x`, `file:C:/x` (Appendix E.2), `C|` for
//!   `C:` (E.2.2), `\` for `/` (E.4): `C:\x` on Windows, an error on Unix.
//! * `file://server/share/x` (E.3.1): `\\server\share\x` on Windows, an error on Unix.
//! * `file:////server/share/x` and `file://///server/share/x` (E.3.2): `\\server\share\x` on
//!   Windows, the POSIX path `//server/share/x` on Unix.
//!
//! * The scheme is case-insensitive; the host `localhost` (any case) or none is this machine.
//! * Percent escapes are decoded as UTF-8 (`%20`, `%C3%A9`); raw spaces and raw non-ASCII text,
//!   which some importers pass unencoded, are taken as they are. `?` and `#` are taken as part of
//!   the path: a folder has no query or fragment, and an importer that does not encode would mean
//!   the character.
//! * A trailing slash is dropped, but not from a root (`/`, `C:\`).
//! * Windows paths get backslashes: Windows accepts `C:/x`, but not in `\\?\` paths, and paths
//!   joined to it (`resources\table.csv`) would mix separators in every message.
//! * On Windows a path without a drive letter (`file:///tmp/x`) is rooted on the current drive,
//!   as Windows itself resolves `\tmp\x`.
//! * On Unix a drive letter is an error, not `/C:/x`: such a path does not exist there, and the
//!   importer that passes one runs the FMU's Windows binary (under wine, say), not this one. A
//!   host other than this machine is an error too: a share cannot be opened by path. The four-slash
//!   form stays a POSIX path (`//tmp/x` is `/tmp/x` to Linux), which is what `"file:///" + path`
//!   in an importer gives.
//! * A drive letter given as the authority (`file://C:/x`, `file://C:\x`), never correct but what
//!   `"file://" + path` gives on Windows, is read as the path.
//!
//! [`parse`] does the work for either style, so both are tested on any platform;
//! [`resource_path`] picks this system's.

use std::fmt;
use std::path::PathBuf;

/// Which operating system's paths to produce.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathStyle {
    Unix,
    Windows,
}

impl PathStyle {
    /// The style of the system this binary is built for.
    pub const NATIVE: PathStyle = if cfg!(windows) { PathStyle::Windows } else { PathStyle::Unix };
}

/// Why a URI gives no usable path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum UriError {
    Empty,
    NotFileUri,
    NoPath,
    Relative,
    /// The text at a `%` that is not followed by two hex digits.
    BadEscape(String),
    NotUtf8,
    Nul,
    /// A host other than this machine (Unix).
    RemoteHost(String),
    /// A Windows drive letter (Unix).
    DriveLetter,
    /// A UNC path without a share (Windows).
    NoShare(String),
}

impl fmt::Display for UriError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            UriError::Empty => write!(f, "it is empty"),
            UriError::NotFileUri => write!(f, "it is not a file: URI"),
            UriError::NoPath => write!(f, "it has no path"),
            UriError::Relative => write!(f, "its path is not absolute"),
            UriError::BadEscape(at) => write!(f, "'{at}' is not a percent escape (% and two hex digits)"),
            UriError::NotUtf8 => write!(f, "its percent escapes do not decode to UTF-8 text"),
            UriError::Nul => write!(f, "it decodes to a path holding a NUL character"),
            UriError::RemoteHost(host) => {
                write!(f, "it names the host '{host}', and a folder on another host cannot be opened by path on this system")
            }
            UriError::DriveLetter => {
                write!(f, "its path starts with a Windows drive letter, which no path on this system has")
            }
            UriError::NoShare(host) => write!(f, "its UNC path on host '{host}' names no share"),
        }
    }
}

/// The path `uri` names, in the given style (see the module documentation for the forms).
pub fn parse(uri: &str, style: PathStyle) -> Result<String, UriError> {
    if uri.is_empty() {
        return Err(UriError::Empty);
    }
    let rest = match uri.get(..5) {
        Some(scheme) if scheme.eq_ignore_ascii_case("file:") => &uri[5..],
        _ => return Err(UriError::NotFileUri),
    };
    let (host, path) = match rest.strip_prefix("//") {
        Some(after) if drive(after).is_some() => ("", after),
        Some(after) => after.split_at(after.find('/').unwrap_or(after.len())),
        None => ("", rest),
    };
    let host = decode(host)?;
    let path = decode(path)?;
    let local = host.is_empty() || host.eq_ignore_ascii_case("localhost");
    match style {
        PathStyle::Unix => {
            if !local {
                Err(UriError::RemoteHost(host))
            } else if drive(&path).is_some() {
                Err(UriError::DriveLetter)
            } else if path.is_empty() {
                Err(UriError::NoPath)
            } else if !path.starts_with('/') {
                Err(UriError::Relative)
            } else {
                Ok(trim_end(path, 1, '/'))
            }
        }
        PathStyle::Windows => {
            if !local {
                unc(&host, &path)
            } else if let Some((letter, tail)) = drive(&path) {
                let tail = tail.replace('/', "\\");
                let tail = if tail.starts_with('\\') { tail } else { format!("\\{tail}") };
                Ok(trim_end(format!("{letter}:{tail}"), 3, '\\'))
            } else if path.starts_with("//") {
                let unc_path = path.trim_start_matches('/');
                let (server, share) = unc_path.split_at(unc_path.find('/').unwrap_or(unc_path.len()));
                unc(server, share)
            } else if path.is_empty() {
                Err(UriError::NoPath)
            } else if !path.starts_with('/') {
                Err(UriError::Relative)
            } else {
                Ok(trim_end(path.replace('/', "\\"), 1, '\\'))
            }
        }
    }
}

/// fmuResourceLocation as a path on this system, or why not, naming the URI.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    parse(uri, PathStyle::NATIVE)
        .map(PathBuf::from)
        .map_err(|why| format!("fmuResourceLocation '{uri}' cannot be used: {why}"))
}

/// The `file:` URI of an absolute path, as an importer passes fmuResourceLocation: `file:///`
/// and the path with `/` separators (a Windows drive path as `/C:/…`), every byte but the
/// unreserved characters of RFC 3986 and the separators percent-encoded (spaces, `%`, `#`,
/// non-ASCII), so that any reader of RFC 8089 gets the path back.
pub fn file_uri(path: &std::path::Path) -> String {
    build(&path.to_string_lossy(), PathStyle::NATIVE)
}

/// [`file_uri`] of a path in the given style (`\` is a separator on Windows only).
fn build(path: &str, style: PathStyle) -> String {
    let text = if style == PathStyle::Windows { path.replace('\\', "/") } else { path.to_string() };
    let text = if text.starts_with('/') { text } else { format!("/{text}") };
    let mut uri = String::from("file://");
    for &b in text.as_bytes() {
        // The colon of a drive letter (file:///C:) stays, as importers and RFC 8089 E.2 write it.
        let drive_colon = b == b':' && uri.len() == "file:///C".len();
        let keep = b.is_ascii_alphanumeric() || b"-._~/".contains(&b) || drive_colon;
        if keep {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

/// The drive letter of a path that starts with one (`C:`, `/C:`, `C|`, `/C|`, then a separator
/// or the end), and the rest after the colon.
fn drive(path: &str) -> Option<(char, &str)> {
    let p = path.strip_prefix('/').unwrap_or(path);
    let b = p.as_bytes();
    let is_drive = b.len() >= 2
        && b[0].is_ascii_alphabetic()
        && (b[1] == b':' || b[1] == b'|')
        && matches!(b.get(2), None | Some(b'/') | Some(b'\\'));
    is_drive.then(|| (b[0] as char, &p[2..]))
}

/// `\\server\share\…` from the server and the path after it (`/share/…`).
fn unc(server: &str, path: &str) -> Result<String, UriError> {
    let path = path.replace('/', "\\");
    let share = path.trim_start_matches('\\').split('\\').next().unwrap_or("");
    if server.is_empty() || share.is_empty() {
        return Err(UriError::NoShare(server.to_string()));
    }
    Ok(trim_end(format!("\\\\{server}\\{}", path.trim_start_matches('\\')), 2, '\\'))
}

/// Drops trailing separators, keeping at least `keep` bytes (the root).
fn trim_end(mut path: String, keep: usize, separator: char) -> String {
    while path.len() > keep && path.ends_with(separator) {
        path.pop();
    }
    path
}

/// Percent-decodes as UTF-8; other bytes pass through as they are.
fn decode(text: &str) -> Result<String, UriError> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let digit = |k: usize| bytes.get(k).and_then(|&b| (b as char).to_digit(16));
            let (Some(high), Some(low)) = (digit(i + 1), digit(i + 2)) else {
                let end = (i + 3).min(bytes.len());
                return Err(UriError::BadEscape(String::from_utf8_lossy(&bytes[i..end]).into_owned()));
            };
            out.push((high * 16 + low) as u8);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let text = String::from_utf8(out).map_err(|_| UriError::NotUtf8)?;
    if text.contains('\0') {
        return Err(UriError::Nul);
    }
    Ok(text)
}

#[cfg(test)]
mod tests {

    #[test]
    fn a_built_uri_reads_back_as_its_path() {
        for path in ["/tmp/crank train é/resources", "/tmp/50% #1/res", "/a"] {
            let uri = build(path, PathStyle::Unix);
            assert!(uri.starts_with("file:///") && !uri.contains(' ') && uri.is_ascii(), "{uri}");
            assert_eq!(parse(&uri, PathStyle::Unix).as_deref(), Ok(path), "{uri}");
        }
        assert_eq!(build("/tmp/a b", PathStyle::Unix), "file:///tmp/a%20b");
        // A backslash is a character of a Unix name, a separator on Windows.
        assert_eq!(build("/tmp/a\\b", PathStyle::Unix), "file:///tmp/a%5Cb");
        // A Windows drive path, written as a Windows importer gives it.
        let uri = build("C:\\Users\\me\\model fmu\\resources", PathStyle::Windows);
        assert_eq!(uri, "file:///C:/Users/me/model%20fmu/resources");
        assert_eq!(parse(&uri, PathStyle::Windows).as_deref(), Ok("C:\\Users\\me\\model fmu\\resources"));
        // Only a drive letter's colon stays; any other colon, and whatever stands where a drive
        // colon would, is encoded like every reserved byte.
        assert_eq!(build("/x y/a:b", PathStyle::Unix), "file:///x%20y/a%3Ab");
        assert_eq!(build("/x:y", PathStyle::Unix), "file:///x:y");
    }

    /// file_uri is the importer's URI of a path on this system (what the master passes).
    #[test]
    fn file_uri_of_a_native_path() {
        let path = if cfg!(windows) { "C:\\tmp\\a b\\é" } else { "/tmp/a b/é" };
        let uri = file_uri(std::path::Path::new(path));
        let expected = if cfg!(windows) { "file:///C:/tmp/a%20b/%C3%A9" } else { "file:///tmp/a%20b/%C3%A9" };
        assert_eq!(uri, expected);
        assert_eq!(resource_path(&uri), Ok(std::path::PathBuf::from(path)));
    }

    use super::PathStyle::{Unix, Windows};
    use super::*;

    /// Every URI must give `unix` in the Unix style and `windows` in the Windows style.
    fn check(uris: &[&str], unix: Result<&str, UriError>, windows: Result<&str, UriError>) {
        for uri in uris {
            assert_eq!(parse(uri, Unix), unix.clone().map(String::from), "{uri} (Unix)");
            assert_eq!(parse(uri, Windows), windows.clone().map(String::from), "{uri} (Windows)");
        }
    }

    #[test]
    fn windows_drive_letters() {
        check(
            &[
                "file:///C:/dir/resources",
                "file:///C:/dir/resources/",
                "file:/C:/dir/resources",
                "file:/C:/dir/resources/",
                "file://localhost/C:/dir/resources",
                "file://LOCALHOST/C:/dir/resources/",
                "file:C:/dir/resources",
                "file:///C|/dir/resources",
                "file:/C|/dir/resources/",
                "file:C|/dir/resources",
                "file:///C%3A/dir/resources",
                "FILE:///C:/dir/resources",
                "file:///C:\\dir\\resources\\",
                "file://C:/dir/resources/",
                "file://C:\\dir\\resources/",
            ],
            Err(UriError::DriveLetter),
            Ok(r"C:\dir\resources"),
        );
        check(&["file:///c|/dir"], Err(UriError::DriveLetter), Ok(r"c:\dir"));
        check(&["file:///C:/", "file:///C:", "file:/C:/", "file://localhost/C:/"], Err(UriError::DriveLetter), Ok(r"C:\"));
    }

    #[test]
    fn unc_shares() {
        check(
            &["file://server/share/dir", "file://server/share/dir/"],
            Err(UriError::RemoteHost("server".into())),
            Ok(r"\\server\share\dir"),
        );
        // The four- and five-slash forms have no host: on Unix they are POSIX paths.
        check(&["file:////server/share/dir", "file:////server/share/dir/"], Ok("//server/share/dir"), Ok(r"\\server\share\dir"));
        check(&["file://///server/share/dir/"], Ok("///server/share/dir"), Ok(r"\\server\share\dir"));
        check(&["file://server/share/"], Err(UriError::RemoteHost("server".into())), Ok(r"\\server\share"));
        check(&["file://server/", "file://server"], Err(UriError::RemoteHost("server".into())), Err(UriError::NoShare("server".into())));
        check(&["file://my%20server/share"], Err(UriError::RemoteHost("my server".into())), Ok(r"\\my server\share"));
    }

    #[test]
    fn unix_paths() {
        check(
            &[
                "file:///tmp/x/resources",
                "file:///tmp/x/resources/",
                "file:/tmp/x/resources",
                "file:/tmp/x/resources//",
                "file://localhost/tmp/x/resources",
                "file://localhost/tmp/x/resources/",
                "File://LocalHost/tmp/x/resources",
            ],
            Ok("/tmp/x/resources"),
            Ok(r"\tmp\x\resources"),
        );
        check(&["file:///", "file:/", "file://localhost/"], Ok("/"), Ok(r"\"));
    }

    #[test]
    fn encoded_and_raw_spaces_and_non_ascii() {
        check(
            &[
                "file:///tmp/fmu%20dir/r%C3%A9sum%C3%A9",
                "file:///tmp/fmu dir/résumé/",
                "file:/tmp/fmu%20dir/résumé",
                "file://localhost/tmp/fmu dir/r%c3%a9sum%c3%a9",
            ],
            Ok("/tmp/fmu dir/résumé"),
            Ok(r"\tmp\fmu dir\résumé"),
        );
        check(
            &["file:///C:/Program%20Files/%C3%A9t%C3%A9/resources/", "file:///C:/Program Files/été/resources"],
            Err(UriError::DriveLetter),
            Ok(r"C:\Program Files\été\resources"),
        );
        check(&["file://server/my%20share/d%C3%A9p%C3%B4t"], Err(UriError::RemoteHost("server".into())), Ok(r"\\server\my share\dépôt"));
        // Characters a URI would encode are taken as written.
        check(&["file:///tmp/a#b?c"], Ok("/tmp/a#b?c"), Ok(r"\tmp\a#b?c"));
    }

    #[test]
    fn unusable_uris_say_why() {
        let both = |uri: &str, why: UriError| check(&[uri], Err(why.clone()), Err(why));
        both("", UriError::Empty);
        for uri in ["http://x", "https://example.com/resources", "/tmp/x", "C:\\dir", "fil:/tmp", "fileX:/tmp", "é"] {
            both(uri, UriError::NotFileUri);
        }
        both("file:///tmp/bad%2", UriError::BadEscape("%2".into()));
        both("file:///tmp/bad%", UriError::BadEscape("%".into()));
        both("file:///tmp/bad%zz/x", UriError::BadEscape("%zz".into()));
        both("file:///tmp/100%/x", UriError::BadEscape("%/x".into()));
        both("file:///tmp/%FF", UriError::NotUtf8);
        both("file:///tmp/%C3", UriError::NotUtf8);
        both("file:///tmp/a%00b", UriError::Nul);
        for uri in ["file:dir", "file:dir/resources", "file:./resources", "file:C:dir"] {
            both(uri, UriError::Relative);
        }
        for uri in ["file:", "file://", "file://localhost"] {
            both(uri, UriError::NoPath);
        }
        check(&["file://otherhost/tmp/x"], Err(UriError::RemoteHost("otherhost".into())), Ok(r"\\otherhost\tmp\x"));
    }

    #[test]
    fn the_error_names_the_uri_and_the_reason() {
        let e = resource_path("http://example/resources").unwrap_err();
        assert_eq!(e, "fmuResourceLocation 'http://example/resources' cannot be used: it is not a file: URI");
        let e = resource_path("file:///tmp/bad%zz").unwrap_err();
        assert!(e.contains("'file:///tmp/bad%zz'") && e.contains("'%zz' is not a percent escape"), "{e}");
        let native = if cfg!(windows) { PathBuf::from(r"C:\fmu dir\resources") } else { PathBuf::from("/fmu dir/resources") };
        let uri = if cfg!(windows) { "file:///C:/fmu%20dir/resources/" } else { "file:///fmu%20dir/resources/" };
        assert_eq!(resource_path(uri), Ok(native));
    }
}
