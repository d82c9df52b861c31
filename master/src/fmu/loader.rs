//! Finding and loading an FMU's binary: the `modelIdentifier` must be a C identifier and the
//! library must lie inside the unpacked FMU; every loader failure carries the dynamic loader's
//! own message and, where the cause is known, a hint. A binary that expects its host to provide
//! libpython (pythonfmu exports) gets it: see [`super::python`].

use super::python;
use crate::error::Error;
use libloading::os::unix::{Library as UnixLibrary, RTLD_LOCAL, RTLD_NOW};
use std::path::{Path, PathBuf};

/// FMI 2.0 (section 2.2.1 and the `modelIdentifier` attribute) requires a C identifier: it
/// names the binary and prefixes the functions of a source FMU.
pub fn check_identifier(id: &str, file: &str) -> Result<(), Error> {
    let mut chars = id.chars();
    let ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if ok {
        return Ok(());
    }
    Err(Error::Fmu {
        file: file.to_string(),
        message: format!(
            "modelDescription.xml: <CoSimulation modelIdentifier=\"{id}\"> is not a C identifier \
             (FMI 2.0: letters, digits and '_', not starting with a digit); it names the binary \
             binaries/linux64/<modelIdentifier>.so"
        ),
    })
}

/// What `binaries/` of the unpacked FMU holds, for messages (`binaries/linux64/a.so, …`).
fn list_binaries(dir: &Path) -> String {
    let mut found = Vec::new();
    let root = dir.join("binaries");
    let mut stack = vec![root.clone()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else { continue };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if let Ok(rel) = p.strip_prefix(dir) {
                found.push(rel.display().to_string());
            }
        }
    }
    found.sort();
    if found.is_empty() {
        "the FMU has no binaries/ folder for this platform (only binaries/linux64 is unpacked)"
            .into()
    } else {
        format!("binaries/ holds: {}", found.join(", "))
    }
}

/// `binaries/linux64/<id>.so` of the unpacked FMU in `dir`, checked to exist and to resolve
/// (symbolic links followed) to a file inside `dir`.
pub fn binary_path(dir: &Path, id: &str, file: &str) -> Result<PathBuf, Error> {
    let fail = |message: String| Error::Fmu { file: file.to_string(), message };
    let so = dir.join("binaries").join("linux64").join(format!("{id}.so"));
    if !so.is_file() {
        return Err(fail(format!(
            "no binary for this platform: binaries/linux64/{id}.so is missing; {}",
            list_binaries(dir)
        )));
    }
    let root = dir.canonicalize().map_err(|e| Error::io(dir, e))?;
    let real = so.canonicalize().map_err(|e| Error::io(&so, e))?;
    if !real.starts_with(&root) {
        return Err(fail(format!(
            "binaries/linux64/{id}.so resolves to {}, outside the unpacked FMU",
            real.display()
        )));
    }
    Ok(real)
}

/// The dynamic loader's message: libloading's Display says only "dlopen failed" and keeps the
/// loader's text in `source()`.
pub fn loader_message(e: &libloading::Error) -> String {
    let mut parts = vec![e.to_string()];
    let mut src = std::error::Error::source(e);
    while let Some(s) = src {
        parts.push(s.to_string());
        src = s.source();
    }
    parts.join(": ")
}

/// The symbol named in `…: undefined symbol: NAME`.
pub fn undefined_symbol(message: &str) -> Option<&str> {
    let rest = &message[message.find("undefined symbol: ")? + "undefined symbol: ".len()..];
    Some(rest.split(|c: char| c.is_whitespace() || c == ',' || c == ')').next().unwrap_or(rest))
}

/// Whether `sym` is a symbol of the Python C API (`Py*`, `_Py*`), which a pythonfmu binary expects
/// its host to provide.
pub fn is_python_symbol(sym: &str) -> bool {
    sym.starts_with("Py") || sym.starts_with("_Py")
}

/// What the ELF header of `so` says is wrong for this host (x86_64, 64-bit, little-endian),
/// if anything. The loader's own message for a foreign machine is often only "cannot open
/// shared object file".
fn foreign_elf(so: &Path) -> Option<String> {
    let mut head = [0u8; 20];
    let mut f = std::fs::File::open(so).ok()?;
    std::io::Read::read_exact(&mut f, &mut head).ok()?;
    if &head[..4] != b"\x7fELF" {
        return Some("the file is not a shared library (ELF) for Linux".into());
    }
    let machine = u16::from_le_bytes([head[18], head[19]]);
    let name = match machine {
        62 => return None,
        3 => "x86 (32-bit)",
        40 => "ARM (32-bit)",
        183 => "aarch64",
        243 => "RISC-V",
        _ => "another architecture",
    };
    Some(format!(
        "the binary is built for {name} (ELF machine {machine}); this host needs x86_64 \
         (binaries/linux64)"
    ))
}

/// A hint for the loader failures whose cause is known.
fn hint(message: &str, so: &Path, dir: &Path) -> Option<String> {
    if let Some(h) = foreign_elf(so) {
        return Some(h);
    }
    if let Some(sym) = undefined_symbol(message) {
        return Some(format!(
            "the binary expects its host process to provide the symbol {sym}; load the \
             library that defines it first (LD_PRELOAD), or link the binary against it"
        ));
    }
    if message.contains("wrong ELF class") {
        return Some("the binary is not a 64-bit library; the FMU needs an x86_64 build".into());
    }
    if message.contains("cannot open shared object file") {
        let needed = message.split(':').find(|p| p.trim().ends_with(".so") || p.contains(".so."));
        return Some(format!(
            "a library the binary needs{} is not installed or not on the loader's path \
             (LD_LIBRARY_PATH); {}",
            needed.map(|n| format!(" ({})", n.trim())).unwrap_or_default(),
            list_binaries(dir)
        ));
    }
    None
}

fn open_local(so: &Path) -> Result<libloading::Library, libloading::Error> {
    // SAFETY: loading a shared library runs its initialisers. An FMU's binary is code the user
    // chose to run; nothing else in this process depends on it. The path is a file we just
    // extracted into our own temporary directory (checked by `binary_path`). RTLD_NOW makes
    // every undefined symbol an error here rather than a process abort at its first call.
    unsafe { UnixLibrary::open(Some(so), RTLD_NOW | RTLD_LOCAL) }.map(Into::into)
}

/// Loads the binary `so` (from [`binary_path`]) of the FMU unpacked in `dir`. When the loader
/// reports an undefined Python symbol, libpython is provided with global visibility and the
/// load is tried once more.
pub fn load(so: &Path, dir: &Path, id: &str, file: &str) -> Result<libloading::Library, Error> {
    let first = match open_local(so) {
        Ok(lib) => return Ok(lib),
        Err(e) => loader_message(&e),
    };
    let fail = |message: String| Error::Fmu {
        file: file.to_string(),
        message: format!("cannot load binaries/linux64/{id}.so: {message}"),
    };
    let Some(sym) = undefined_symbol(&first).filter(|s| is_python_symbol(s)) else {
        return Err(fail(match hint(&first, so, dir) {
            Some(h) => format!("{first}\n  hint: {h}"),
            None => first,
        }));
    };
    let provided = python::provide_libpython().map_err(|why| {
        fail(format!(
            "{first}\n  hint: the binary expects the host to provide libpython (undefined \
             {sym}, as pythonfmu exports do), and none could be loaded: {why}\n  {}",
            python::HOW_TO_SUPPLY
        ))
    })?;
    open_local(so).map_err(|e| {
        fail(format!(
            "{}\n  (after loading {} with global symbols for the undefined {sym})",
            loader_message(&e),
            provided
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifiers() {
        for ok in ["exo", "_x1", "Fixture_2"] {
            assert!(check_identifier(ok, "f.fmu").is_ok(), "{ok}");
        }
        for bad in ["", "1x", "../../../../opt/x/libevil", "a b", "a-b", "a.so", "é"] {
            let e = check_identifier(bad, "f.fmu").unwrap_err().to_string();
            assert!(e.contains("f.fmu") && e.contains("modelIdentifier"), "{e}");
        }
    }

    #[test]
    fn a_binary_that_resolves_outside_the_fmu_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let bin = dir.path().join("binaries/linux64");
        std::fs::create_dir_all(&bin).unwrap();
        let outside = tempfile::NamedTempFile::new().unwrap();
        std::os::unix::fs::symlink(outside.path(), bin.join("m.so")).unwrap();
        let e = binary_path(dir.path(), "m", "m.fmu").unwrap_err().to_string();
        assert!(e.contains("m.fmu") && e.contains("outside the unpacked FMU"), "{e}");
        std::fs::write(bin.join("n.so"), b"x").unwrap();
        assert!(binary_path(dir.path(), "n", "m.fmu")
            .unwrap()
            .starts_with(dir.path().canonicalize().unwrap()));
    }

    #[test]
    fn undefined_symbols_are_found_in_loader_messages() {
        let m = "dlopen failed: /tmp/x/binaries/linux64/ctl.so: undefined symbol: _Py_NoneStruct";
        assert_eq!(undefined_symbol(m), Some("_Py_NoneStruct"));
        assert!(is_python_symbol("_Py_NoneStruct") && is_python_symbol("PyFloat_AsDouble"));
        assert!(!is_python_symbol("cblas_dgemm"));
        assert_eq!(undefined_symbol("libfoo.so: cannot open shared object file"), None);
    }
}
