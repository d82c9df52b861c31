//! Sets `EXO_OSIM_READER_ID`: a fingerprint of the sources that turn a `.osim` file into the
//! parsed model (the `.osim` reader, the multibody tree, the XML reader) and of `Cargo.lock`
//! (the versions of the libraries the parsed form is serialized with), and of the target and
//! compiler the FMU is built for and with. The cache of parsed
//! models (`src/model_cache.rs`) keys its entries by it, so a build with a changed reader
//! never reads an entry an older reader wrote.

use std::hash::{DefaultHasher, Hasher};
use std::path::{Path, PathBuf};

/// Every file below `dir`, sorted (the fingerprint does not depend on the directory's order).
fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(read) = std::fs::read_dir(dir) else {
        panic!("cannot read {} (the reader's sources)", dir.display());
    };
    for e in read.flatten() {
        let p = e.path();
        if p.is_dir() {
            files(&p, out);
        } else {
            out.push(p);
        }
    }
}

fn main() {
    let here = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let root = here.parent().expect("fmu-human sits in the workspace");
    let mut paths = Vec::new();
    for crate_dir in ["osim/src", "multibody/src", "xml-tree/src"] {
        let dir = root.join(crate_dir);
        println!("cargo:rerun-if-changed={}", dir.display());
        files(&dir, &mut paths);
    }
    paths.sort();
    paths.push(root.join("Cargo.lock"));
    // SipHash with fixed keys: the same sources give the same fingerprint on every build.
    let mut h = DefaultHasher::new();
    for var in ["TARGET", "RUSTC", "PROFILE"] {
        let value = std::env::var(var).unwrap_or_default();
        h.write(var.as_bytes());
        h.write(value.as_bytes());
    }
    // The compiler's own version (`rustc -V`), not just its path.
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let version = std::process::Command::new(rustc).arg("-V").output();
    h.write(&version.map(|o| o.stdout).unwrap_or_default());
    for p in &paths {
        println!("cargo:rerun-if-changed={}", p.display());
        let rel = p.strip_prefix(root).unwrap_or(p);
        h.write(rel.to_string_lossy().as_bytes());
        h.write(&std::fs::read(p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display())));
    }
    println!("cargo:rustc-env=EXO_OSIM_READER_ID={:016x}", h.finish());
}
