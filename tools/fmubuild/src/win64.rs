//! The win64 binary: `RailWear.dll` for x86_64-pc-windows-gnu, cross-built here with Debian's
//! Rust toolchain (`rustc-web`, `cargo-web`, `rust-web-src`) and MinGW-w64, set up by
//! `tools/cross/setup.sh`. No prebuilt Windows std exists for that toolchain, so cargo builds
//! std from its source (`-Zbuild-std`, an unstable option: `RUSTC_BOOTSTRAP=1`, and the
//! toolchain's version is pinned in `tools/cross/rust-version`). The Linux build keeps the
//! machine's own toolchain.

use crate::pe;
use railwear::fmi2::EXPORTED_FUNCTIONS;
use std::path::{Path, PathBuf};
use std::process::Command;

pub const TARGET: &str = "x86_64-pc-windows-gnu";

/// The pinned upstream version of the cross toolchain (`tools/cross/rust-version`).
pub fn pinned_version() -> &'static str {
    include_str!("../../cross/rust-version").trim()
}

/// Windows system DLLs the FMU may import (compared case-insensitively; a trailing `*` is a
/// prefix): the C runtime, the kernel and the libraries Rust's std links.
const SYSTEM_DLLS: [&str; 13] = [
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "ucrtbase.dll",
    "api-ms-win-*",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "advapi32.dll",
    "userenv.dll",
    "ws2_32.dll",
    "secur32.dll",
    "synchronization.dll",
    "shell32.dll",
];

pub fn is_system_dll(name: &str) -> bool {
    let n = name.to_ascii_lowercase();
    SYSTEM_DLLS.iter().any(|s| match s.strip_suffix('*') {
        Some(prefix) => n.starts_with(prefix),
        None => n == *s,
    })
}

/// The cross toolchain: Debian's cargo and rustc of the pinned version, std's source, MinGW.
pub struct Toolchain {
    cargo: PathBuf,
    rustc: PathBuf,
    strip: String,
}

fn env_path(var: &str, default: &str) -> PathBuf {
    std::env::var_os(var).map(PathBuf::from).unwrap_or_else(|| PathBuf::from(default))
}

fn output_of(tool: &Path, args: &[&str]) -> Result<String, String> {
    let out = Command::new(tool)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", tool.display()))?;
    if !out.status.success() {
        return Err(format!("{} {} failed", tool.display(), args.join(" ")));
    }
    Ok(String::from_utf8_lossy(&out.stdout).trim().to_string())
}

impl Toolchain {
    /// Finds the toolchain (`RAILWEAR_CROSS_CARGO`, `RAILWEAR_CROSS_RUSTC` override the paths
    /// /usr/bin/cargo and /usr/bin/rustc); the error says what is missing, on one line.
    pub fn find() -> Result<Toolchain, String> {
        let setup = "run `bash tools/cross/setup.sh`";
        let cargo = env_path("RAILWEAR_CROSS_CARGO", "/usr/bin/cargo");
        let rustc = env_path("RAILWEAR_CROSS_RUSTC", "/usr/bin/rustc");
        for tool in [&cargo, &rustc] {
            if !tool.is_file() {
                return Err(format!("{} not found ({setup})", tool.display()));
            }
        }
        let pinned = pinned_version();
        let version = output_of(&rustc, &["--version"])?;
        if version.split_whitespace().nth(1) != Some(pinned) {
            return Err(format!(
                "{} is '{version}', not the pinned {pinned} ({setup})",
                rustc.display()
            ));
        }
        let sysroot = output_of(&rustc, &["--print", "sysroot"])?;
        let std_src = Path::new(&sysroot).join("lib/rustlib/src/rust/library/std");
        if !std_src.is_dir() {
            return Err(format!("std's source {} not found ({setup})", std_src.display()));
        }
        let gcc = PathBuf::from("x86_64-w64-mingw32-gcc");
        output_of(&gcc, &["--version"])
            .map_err(|_| format!("x86_64-w64-mingw32-gcc (MinGW-w64) not found ({setup})"))?;
        Ok(Toolchain { cargo, rustc, strip: "x86_64-w64-mingw32-strip".to_string() })
    }

    pub fn describe(&self) -> String {
        format!(
            "{} with {} (Rust {})",
            self.cargo.display(),
            self.rustc.display(),
            pinned_version()
        )
    }

    /// Builds the DLL into `<target>/win64`; returns its path.
    pub fn build(&self, root: &Path, target: &Path) -> Result<PathBuf, String> {
        let dir = target.join("win64");
        let status = Command::new(&self.cargo)
            .args(["build", "--release", "--lib", "-p", "railwear", "--locked"])
            .args(["--target", TARGET, "-Zbuild-std=std,panic_unwind"])
            .env("RUSTC", &self.rustc)
            .env("RUSTC_BOOTSTRAP", "1")
            .env("CARGO_TARGET_DIR", &dir)
            .env_remove("RUSTC_WRAPPER")
            .env_remove("RUSTFLAGS")
            .env_remove("CARGO_ENCODED_RUSTFLAGS")
            .current_dir(root)
            .status()
            .map_err(|e| format!("cannot run {}: {e}", self.cargo.display()))?;
        if !status.success() {
            return Err(format!("the win64 cargo build failed ({status})"));
        }
        Ok(Self::built_dll(target))
    }

    pub fn built_dll(target: &Path) -> PathBuf {
        target.join("win64").join(TARGET).join("release/railwear.dll")
    }

    /// A stripped copy in `staging` (the export table stays: it is not the symbol table).
    pub fn strip_copy(&self, dll: &Path, staging: &Path, name: &str) -> Result<PathBuf, String> {
        std::fs::create_dir_all(staging).map_err(|e| format!("{}: {e}", staging.display()))?;
        let out = staging.join(name);
        let status = Command::new(&self.strip)
            .arg("--strip-unneeded")
            .arg("-o")
            .arg(&out)
            .arg(dll)
            .status()
            .map_err(|e| format!("cannot run {}: {e}", self.strip))?;
        if !status.success() {
            return Err(format!("{} {} failed", self.strip, dll.display()));
        }
        Ok(out)
    }
}

/// Checks that the DLL exports exactly the fmi2 functions and imports only system DLLs.
pub fn check_dll(dll: &Path) -> Result<(), String> {
    let data = std::fs::read(dll).map_err(|e| format!("{}: {e}", dll.display()))?;
    let t = pe::read_tables(&data).map_err(|e| format!("{}: {e}", dll.display()))?;
    let missing: Vec<&str> =
        EXPORTED_FUNCTIONS.iter().copied().filter(|f| !t.exports.iter().any(|e| e == f)).collect();
    if !missing.is_empty() {
        return Err(format!("{} does not export {}", dll.display(), missing.join(", ")));
    }
    let extra: Vec<&String> =
        t.exports.iter().filter(|e| !EXPORTED_FUNCTIONS.contains(&e.as_str())).collect();
    if !extra.is_empty() {
        return Err(format!("{} exports more than the fmi2 functions: {extra:?}", dll.display()));
    }
    println!("win64: exports exactly the {} fmi2 functions", EXPORTED_FUNCTIONS.len());
    let foreign: Vec<&String> = t.imports.iter().filter(|i| !is_system_dll(i)).collect();
    if !foreign.is_empty() {
        return Err(format!("{} imports non-system DLLs {foreign:?}", dll.display()));
    }
    println!("win64: imports only system DLLs: {}", t.imports.join(" "));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn system_dlls_are_the_windows_ones() {
        for n in ["KERNEL32.dll", "msvcrt.dll", "api-ms-win-core-synch-l1-2-0.dll", "WS2_32.dll"] {
            assert!(is_system_dll(n), "{n}");
        }
        for n in ["libgcc_s_seh-1.dll", "libwinpthread-1.dll", "python311.dll", "api.dll"] {
            assert!(!is_system_dll(n), "{n}");
        }
    }

    #[test]
    fn the_pin_is_a_version() {
        let v = pinned_version();
        assert_eq!(v.split('.').count(), 3, "{v}");
        assert!(v.split('.').all(|p| p.parse::<u32>().is_ok()), "{v}");
    }
}
