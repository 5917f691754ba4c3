//! The two tables of a Windows DLL (PE32+) the build checks: the names it exports and the DLLs it
//! imports (the import and delay-import directories). A small reader of the PE format: the DOS
//! stub's pointer, the COFF header, the optional header's data directories and the section table
//! that maps their relative virtual addresses to file offsets.

/// What a DLL exports and imports.
#[derive(Debug, PartialEq)]
pub struct DllTables {
    /// Exported names, as in the export name table (sorted by the linker).
    pub exports: Vec<String>,
    /// Imported DLL names, in the order of the import directory, then the delay imports.
    pub imports: Vec<String>,
}

struct Section {
    va: u32,
    size: u32,
    raw: u32,
    raw_size: u32,
}

struct Pe<'a> {
    data: &'a [u8],
    sections: Vec<Section>,
}

fn u16_at(d: &[u8], off: usize) -> Result<u16, String> {
    d.get(off..off + 2)
        .map(|b| u16::from_le_bytes([b[0], b[1]]))
        .ok_or_else(|| format!("truncated at offset {off:#x}"))
}

fn u32_at(d: &[u8], off: usize) -> Result<u32, String> {
    d.get(off..off + 4)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .ok_or_else(|| format!("truncated at offset {off:#x}"))
}

impl Pe<'_> {
    /// The file offset of a relative virtual address.
    fn offset(&self, rva: u32) -> Result<usize, String> {
        for s in &self.sections {
            let end = s.va as u64 + s.size.max(s.raw_size) as u64;
            if rva >= s.va && (rva as u64) < end && rva - s.va < s.raw_size {
                return Ok((s.raw + (rva - s.va)) as usize);
            }
        }
        Err(format!("address {rva:#x} is in no section"))
    }

    fn u32_rva(&self, rva: u32) -> Result<u32, String> {
        u32_at(self.data, self.offset(rva)?)
    }

    /// The NUL-terminated name at `rva`.
    fn name(&self, rva: u32) -> Result<String, String> {
        let start = self.offset(rva)?;
        let rest = &self.data[start..];
        let len = rest.iter().position(|&c| c == 0).ok_or("unterminated name")?;
        String::from_utf8(rest[..len].to_vec()).map_err(|_| "a name is not UTF-8".to_string())
    }
}

/// Reads the export and import tables of a PE32+ (64-bit) image.
pub fn read_tables(data: &[u8]) -> Result<DllTables, String> {
    if data.get(..2) != Some(b"MZ") {
        return Err("not a PE file (no MZ header)".to_string());
    }
    let pe = u32_at(data, 0x3c)? as usize;
    if data.get(pe..pe + 4) != Some(b"PE\0\0") {
        return Err("not a PE file (no PE signature)".to_string());
    }
    let coff = pe + 4;
    let n_sections = u16_at(data, coff + 2)? as usize;
    let opt_size = u16_at(data, coff + 16)? as usize;
    let opt = coff + 20;
    if u16_at(data, opt)? != 0x20b {
        return Err("not a 64-bit (PE32+) image".to_string());
    }
    let n_dirs = u32_at(data, opt + 108)? as usize;
    let dir = |i: usize| -> Result<(u32, u32), String> {
        if i >= n_dirs {
            return Ok((0, 0));
        }
        Ok((u32_at(data, opt + 112 + 8 * i)?, u32_at(data, opt + 116 + 8 * i)?))
    };
    let mut sections = Vec::with_capacity(n_sections);
    for k in 0..n_sections {
        let s = opt + opt_size + 40 * k;
        sections.push(Section {
            size: u32_at(data, s + 8)?,
            va: u32_at(data, s + 12)?,
            raw_size: u32_at(data, s + 16)?,
            raw: u32_at(data, s + 20)?,
        });
    }
    let pe = Pe { data, sections };
    let mut exports = Vec::new();
    let (export_rva, _) = dir(0)?;
    if export_rva != 0 {
        let n_names = pe.u32_rva(export_rva + 24)?;
        let names = pe.u32_rva(export_rva + 32)?;
        for k in 0..n_names {
            exports.push(pe.name(pe.u32_rva(names + 4 * k)?)?);
        }
    }
    let mut imports = Vec::new();
    // Import descriptors (20 bytes, name at +12) and delay-import descriptors (32 bytes, name
    // at +4), each list ended by a zeroed descriptor.
    for (index, size, name_at) in [(1, 20, 12), (13, 32, 4)] {
        let (rva, _) = dir(index)?;
        if rva == 0 {
            continue;
        }
        for k in 0.. {
            let name = pe.u32_rva(rva + size * k + name_at)?;
            if name == 0 {
                break;
            }
            imports.push(pe.name(name)?);
        }
    }
    Ok(DllTables { exports, imports })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A minimal PE32+ image: one section at RVA 0x1000 (file offset 0x200) holding an export
    /// directory with `exports` and an import directory with `imports`.
    fn image(exports: &[&str], imports: &[&str]) -> Vec<u8> {
        let mut d = vec![0u8; 0x200];
        d[..2].copy_from_slice(b"MZ");
        d[0x3c..0x40].copy_from_slice(&0x40u32.to_le_bytes());
        d[0x40..0x44].copy_from_slice(b"PE\0\0");
        let (coff, opt_size) = (0x44, 240u16);
        d[coff..coff + 2].copy_from_slice(&0x8664u16.to_le_bytes());
        d[coff + 2..coff + 4].copy_from_slice(&1u16.to_le_bytes());
        d[coff + 16..coff + 18].copy_from_slice(&opt_size.to_le_bytes());
        let opt = coff + 20;
        d[opt..opt + 2].copy_from_slice(&0x20bu16.to_le_bytes());
        d[opt + 108..opt + 112].copy_from_slice(&16u32.to_le_bytes());
        // Section contents, addressed from RVA 0x1000.
        let mut s = vec![0u8; 40]; // export directory
        let names_at = s.len();
        s.resize(names_at + 4 * exports.len(), 0);
        let mut name_rvas = Vec::new();
        for e in exports {
            name_rvas.push(0x1000 + s.len() as u32);
            s.extend_from_slice(e.as_bytes());
            s.push(0);
        }
        for (k, r) in name_rvas.iter().enumerate() {
            s[names_at + 4 * k..names_at + 4 * k + 4].copy_from_slice(&r.to_le_bytes());
        }
        s[24..28].copy_from_slice(&(exports.len() as u32).to_le_bytes());
        s[32..36].copy_from_slice(&(0x1000 + names_at as u32).to_le_bytes());
        let imports_at = s.len();
        s.resize(imports_at + 20 * (imports.len() + 1), 0);
        for (k, i) in imports.iter().enumerate() {
            let r = 0x1000 + s.len() as u32;
            s.extend_from_slice(i.as_bytes());
            s.push(0);
            let at = imports_at + 20 * k + 12;
            s[at..at + 4].copy_from_slice(&r.to_le_bytes());
        }
        let dirs = opt + 112;
        d[dirs..dirs + 4].copy_from_slice(&0x1000u32.to_le_bytes());
        d[dirs + 8..dirs + 12].copy_from_slice(&(0x1000 + imports_at as u32).to_le_bytes());
        let sec = opt + opt_size as usize;
        d[sec..sec + 5].copy_from_slice(b".data");
        for (at, v) in [(8, s.len() as u32), (12, 0x1000), (16, s.len() as u32), (20, 0x200)] {
            d[sec + at..sec + at + 4].copy_from_slice(&v.to_le_bytes());
        }
        d.extend_from_slice(&s);
        d
    }

    #[test]
    fn reads_exports_and_imports() {
        let t =
            read_tables(&image(&["fmi2DoStep", "fmi2GetReal"], &["KERNEL32.dll", "msvcrt.dll"]))
                .unwrap();
        assert_eq!(t.exports, ["fmi2DoStep", "fmi2GetReal"]);
        assert_eq!(t.imports, ["KERNEL32.dll", "msvcrt.dll"]);
        let empty = read_tables(&image(&[], &[])).unwrap();
        assert!(empty.exports.is_empty() && empty.imports.is_empty());
    }

    #[test]
    fn refuses_what_is_not_a_complete_pe32_plus_image() {
        assert!(read_tables(b"\x7fELF").unwrap_err().contains("MZ"));
        let good = image(&["a"], &["b.dll"]);
        assert!(read_tables(&good[..0x100]).is_err());
        assert!(read_tables(&good[..0x210]).is_err());
        let mut pe32 = good.clone();
        pe32[0x58] = 0x0b;
        pe32[0x59] = 0x01;
        assert!(read_tables(&pe32).unwrap_err().contains("PE32+"));
    }
}
