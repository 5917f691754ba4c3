//! The FMU build tool:
//! `cargo run -p fmubuild --release -- [--xml-only] [--no-build] [--platforms LIST] [--out PATH]`.
//!
//! 1. writes `modelDescription/modelDescription.xml` from the variable table;
//! 2. builds the release cdylib (`cargo build --release --lib -p railwear`) for linux64 and, when
//!    the cross toolchain of `tools/cross/setup.sh` is there (or `--platforms` asks for it), the
//!    win64 DLL (see [`win64`]);
//! 3. checks that each library exports the fmi2 functions and needs only system libraries;
//! 4. zips `dist/RailWear.fmu`: modelDescription.xml (one for both platforms),
//!    `binaries/linux64/RailWear.so`, `binaries/win64/RailWear.dll`, `resources/` and
//!    `documentation/index.html` (deflate, forward slashes).

#![deny(unsafe_code)]

mod pe;
mod win64;

use railwear::fmi2::EXPORTED_FUNCTIONS;
use railwear::model::{doc, variables, xml};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use zip::write::SimpleFileOptions;
use zip::CompressionMethod;

/// Shared libraries the FMU may need: the C runtime of any Linux system.
const SYSTEM_LIBRARIES: [&str; 7] =
    ["libc.so", "libm.so", "libgcc_s.so", "ld-linux", "libpthread.so", "libdl.so", "librt.so"];

/// The FMI platforms this tool can build.
const PLATFORMS: [&str; 2] = ["linux64", "win64"];

struct Options {
    xml_only: bool,
    build: bool,
    /// None: linux64, and win64 when its toolchain is there.
    platforms: Option<Vec<String>>,
    out: Option<PathBuf>,
}

/// `linux64,win64` as a list of known, distinct platforms.
fn parse_platforms(list: &str) -> Result<Vec<String>, String> {
    let mut out: Vec<String> = Vec::new();
    for p in list.split(',').map(str::trim) {
        if p == "darwin64" {
            return Err("darwin64 cannot be built here (no macOS SDK)".to_string());
        }
        if !PLATFORMS.contains(&p) {
            return Err(format!("unknown platform '{p}' (known: {})", PLATFORMS.join(", ")));
        }
        if !out.iter().any(|o| o == p) {
            out.push(p.to_string());
        }
    }
    Ok(out)
}

fn parse_args() -> Result<Options, String> {
    let mut o = Options { xml_only: false, build: true, platforms: None, out: None };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--xml-only" => o.xml_only = true,
            "--no-build" => o.build = false,
            "--platforms" => {
                o.platforms =
                    Some(parse_platforms(&args.next().ok_or("--platforms needs a list")?)?)
            }
            "--out" => o.out = Some(PathBuf::from(args.next().ok_or("--out needs a path")?)),
            "-h" | "--help" => {
                println!(
                    "usage: fmubuild [--xml-only] [--no-build] [--platforms linux64,win64] \
                     [--out dist/RailWear.fmu]\n\
                     Without --platforms: linux64, and win64 when the cross toolchain of \
                     tools/cross/setup.sh is installed."
                );
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument '{other}' (see --help)")),
        }
    }
    Ok(o)
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("the workspace root exists")
}

/// Writes the XML only when it changed; returns its text.
fn write_model_description(root: &Path) -> Result<String, String> {
    let text = xml::model_description(&variables::table());
    let path = root.join("modelDescription/modelDescription.xml");
    std::fs::create_dir_all(path.parent().expect("has a parent"))
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
        std::fs::write(&path, &text).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    } else {
        println!("{} is up to date", path.display());
    }
    Ok(text)
}

fn build_library(root: &Path) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let status = Command::new(cargo)
        .args(["build", "--release", "--lib", "-p", "railwear"])
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("cargo build --release --lib failed: {status}"))
    }
}

fn run_tool(tool: &str, args: &[&str]) -> Result<String, String> {
    let out = Command::new(tool)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run {tool} (binutils): {e}"))?;
    if !out.status.success() {
        return Err(format!("{tool} {args:?} failed: {}", String::from_utf8_lossy(&out.stderr)));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Checks the exported fmi2 symbols (`nm -D --defined-only`) and the NEEDED libraries
/// (`readelf -d`).
fn check_library(so: &Path) -> Result<(), String> {
    let so_s = so.to_str().ok_or("library path is not UTF-8")?;
    let nm = run_tool("nm", &["-D", "--defined-only", so_s])?;
    let defined: Vec<&str> = nm.lines().filter_map(|l| l.split_whitespace().nth(2)).collect();
    let missing: Vec<&str> =
        EXPORTED_FUNCTIONS.iter().copied().filter(|f| !defined.contains(f)).collect();
    if !missing.is_empty() {
        return Err(format!("{} does not export {}", so.display(), missing.join(", ")));
    }
    let extra: Vec<&&str> = defined
        .iter()
        .filter(|s| s.starts_with("fmi2") && !EXPORTED_FUNCTIONS.contains(s))
        .collect();
    if !extra.is_empty() {
        return Err(format!("{} exports unexpected fmi2 symbols {extra:?}", so.display()));
    }
    println!("exports all {} fmi2 functions", EXPORTED_FUNCTIONS.len());
    let dynamic = run_tool("readelf", &["-d", so_s])?;
    let needed: Vec<String> = dynamic
        .lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| l.split('[').nth(1).map(|s| s.trim_end_matches(']').to_string()))
        .collect();
    let foreign: Vec<&String> =
        needed.iter().filter(|n| !SYSTEM_LIBRARIES.iter().any(|s| n.starts_with(s))).collect();
    if !foreign.is_empty() {
        return Err(format!("{} needs non-system libraries {foreign:?}", so.display()));
    }
    println!("needs only system libraries: {}", needed.join(" "));
    Ok(())
}

/// A copy of the library without its symbol table and debug sections (`strip --strip-unneeded`
/// keeps the dynamic symbols an importer binds); the unstripped copy when `strip` is missing.
fn strip_copy(so: &Path, staging: &Path) -> Result<PathBuf, String> {
    std::fs::create_dir_all(staging).map_err(|e| format!("{}: {e}", staging.display()))?;
    let out = staging.join(format!("{}.so", xml::MODEL_IDENTIFIER));
    let (so_s, out_s) =
        (so.to_str().ok_or("path is not UTF-8")?, out.to_str().ok_or("path is not UTF-8")?);
    match run_tool("strip", &["--strip-unneeded", "-o", out_s, so_s]) {
        Ok(_) => Ok(out),
        Err(e) => {
            eprintln!("fmubuild: warning: {e}; packing the unstripped library");
            std::fs::copy(so, &out).map_err(|e| format!("{}: {e}", out.display()))?;
            Ok(out)
        }
    }
}

/// Files under `dir`, sorted, as (archive path with forward slashes, file path).
fn collect_files(dir: &Path, prefix: &str, out: &mut Vec<(String, PathBuf)>) -> Result<(), String> {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let name = e.file_name().to_string_lossy().into_owned();
        let path = e.path();
        let archive = format!("{prefix}/{name}");
        if path.is_dir() {
            collect_files(&path, &archive, out)?;
        } else if path.is_file() {
            out.push((archive, path));
        }
    }
    Ok(())
}

/// Writes the FMU; `binaries` are (archive path, file) pairs.
fn write_fmu(
    out: &Path,
    xml_text: &str,
    binaries: &[(String, PathBuf)],
    resources: &Path,
    html: &str,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", out.display());
    std::fs::create_dir_all(out.parent().expect("has a parent")).map_err(|e| err(&e))?;
    let file = std::fs::File::create(out).map_err(|e| err(&e))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let put = |zip: &mut zip::ZipWriter<std::fs::File>,
               name: &str,
               data: &[u8],
               mode: u32|
     -> Result<(), String> {
        zip.start_file(name, opts.unix_permissions(mode)).map_err(|e| err(&e))?;
        zip.write_all(data).map_err(|e| err(&e))
    };
    put(&mut zip, "modelDescription.xml", xml_text.as_bytes(), 0o644)?;
    for (name, lib) in binaries {
        let data = std::fs::read(lib).map_err(|e| format!("{}: {e}", lib.display()))?;
        put(&mut zip, name, &data, 0o755)?;
    }
    put(&mut zip, "documentation/index.html", html.as_bytes(), 0o644)?;
    let mut files = Vec::new();
    if resources.is_dir() {
        collect_files(resources, "resources", &mut files)?;
    }
    for (name, path) in &files {
        let data = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        put(&mut zip, name, &data, 0o644)?;
    }
    zip.finish().map_err(|e| err(&e))?;
    println!("packed {} resource files", files.len());
    Ok(())
}

/// The linux64 library: built (unless `--no-build`), stripped and checked.
fn linux64(root: &Path, target: &Path, build: bool) -> Result<PathBuf, String> {
    if build {
        build_library(root)?;
    }
    let so = target.join("release/librailwear.so");
    if !so.is_file() {
        return Err(format!(
            "{} not found: build with `cargo build --release --lib`",
            so.display()
        ));
    }
    let so = strip_copy(&so, &target.join("fmu-staging"))?;
    check_library(&so)?;
    Ok(so)
}

/// The win64 DLL: built with the cross toolchain (unless `--no-build`), stripped and checked.
fn win64(
    root: &Path,
    target: &Path,
    tc: &win64::Toolchain,
    build: bool,
) -> Result<PathBuf, String> {
    let dll = if build {
        println!("win64: building with {} (the first build compiles std too)", tc.describe());
        tc.build(root, target)?
    } else {
        win64::Toolchain::built_dll(target)
    };
    if !dll.is_file() {
        return Err(format!("{} not found: build without --no-build", dll.display()));
    }
    let name = format!("{}.dll", xml::MODEL_IDENTIFIER);
    let dll = tc.strip_copy(&dll, &target.join("fmu-staging-win64"), &name)?;
    win64::check_dll(&dll)?;
    Ok(dll)
}

/// The platforms to pack: the ones asked for, or linux64 and win64 when its toolchain is
/// there. A win64 that was asked for and cannot be built is an error.
fn choose_platforms(
    asked: Option<Vec<String>>,
) -> Result<(Vec<String>, Option<win64::Toolchain>), String> {
    match asked {
        Some(list) => {
            let tc = if list.iter().any(|p| p == "win64") {
                Some(
                    win64::Toolchain::find()
                        .map_err(|e| format!("win64 was asked for but cannot be built: {e}"))?,
                )
            } else {
                None
            };
            Ok((list, tc))
        }
        None => match win64::Toolchain::find() {
            Ok(tc) => Ok((vec!["linux64".into(), "win64".into()], Some(tc))),
            Err(e) => {
                println!("win64: not built ({e}); packing linux64 only");
                Ok((vec!["linux64".into()], None))
            }
        },
    }
}

fn run() -> Result<(), String> {
    let o = parse_args()?;
    let root = repo_root();
    let xml_text = write_model_description(&root)?;
    if o.xml_only {
        return Ok(());
    }
    let (platforms, toolchain) = choose_platforms(o.platforms)?;
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let target = if target.is_absolute() { target } else { root.join(target) };
    let mut binaries = Vec::new();
    for p in &platforms {
        let (lib, ext) = match (p.as_str(), &toolchain) {
            ("win64", tc) => {
                let tc = tc.as_ref().ok_or("win64 was chosen without its toolchain")?;
                (win64(&root, &target, tc, o.build)?, "dll")
            }
            _ => (linux64(&root, &target, o.build)?, "so"),
        };
        binaries.push((format!("binaries/{p}/{}.{ext}", xml::MODEL_IDENTIFIER), lib));
    }
    let names: Vec<&str> = platforms.iter().map(String::as_str).collect();
    let html = doc::index_html(&variables::table(), &names);
    let out = o.out.unwrap_or_else(|| root.join("dist/RailWear.fmu"));
    write_fmu(&out, &xml_text, &binaries, &root.join("resources"), &html)?;
    let size = std::fs::metadata(&out).map_err(|e| format!("{}: {e}", out.display()))?.len();
    let mut libs = Vec::new();
    for (name, lib) in &binaries {
        let n = std::fs::metadata(lib).map_err(|e| format!("{}: {e}", lib.display()))?.len();
        libs.push(format!("{name} {n} bytes"));
    }
    println!("wrote {} ({} bytes; {})", out.display(), size, libs.join(", "));
    println!("packed platforms: {}", names.join(", "));
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmubuild: error: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resources_are_listed_sorted_with_forward_slashes_and_no_empty_dirs() {
        let d = std::env::temp_dir().join(format!("fmubuild-res-{}", std::process::id()));
        std::fs::create_dir_all(d.join("profiles/sub")).unwrap();
        std::fs::create_dir_all(d.join("empty")).unwrap();
        std::fs::write(d.join("profiles/b.prw"), "b").unwrap();
        std::fs::write(d.join("profiles/a.prr"), "a").unwrap();
        std::fs::write(d.join("profiles/sub/c.txt"), "c").unwrap();
        let mut files = Vec::new();
        collect_files(&d, "resources", &mut files).unwrap();
        let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "resources/profiles/a.prr",
                "resources/profiles/b.prw",
                "resources/profiles/sub/c.txt"
            ]
        );
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn platform_lists_are_checked() {
        assert_eq!(parse_platforms("linux64, win64,linux64").unwrap(), ["linux64", "win64"]);
        assert!(parse_platforms("darwin64").unwrap_err().contains("macOS"));
        assert!(parse_platforms("win32").unwrap_err().contains("win32"));
        assert!(parse_platforms("").is_err());
    }

    #[test]
    fn system_library_list_accepts_the_c_runtime_only() {
        let ok = |n: &str| SYSTEM_LIBRARIES.iter().any(|s| n.starts_with(s));
        assert!(
            ok("libc.so.6") && ok("libgcc_s.so.1") && ok("ld-linux-x86-64.so.2") && ok("libm.so.6")
        );
        assert!(!ok("libstdc++.so.6") && !ok("libpython3.11.so") && !ok("libcosimc.so"));
    }
}
