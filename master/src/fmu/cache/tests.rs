use super::*;
use std::io::Write;
use std::os::unix::fs::PermissionsExt;

/// A small FMU-shaped archive whose binary holds `tag` (so each tag gives another entry).
fn fmu(dir: &Path, tag: &str, size: usize) -> PathBuf {
    let path = dir.join(format!("{tag}.fmu"));
    let mut z = zip::ZipWriter::new(File::create(&path).unwrap());
    let o = zip::write::SimpleFileOptions::default();
    let mut bin = tag.as_bytes().to_vec();
    bin.resize(size, b'x');
    for (name, data) in [
        ("modelDescription.xml", b"<fmiModelDescription/>".to_vec()),
        ("binaries/linux64/m.so", bin),
        ("resources/r.txt", b"resource".to_vec()),
        ("documentation/index.html", b"not unpacked".to_vec()),
    ] {
        z.start_file(name, o).unwrap();
        z.write_all(&data).unwrap();
    }
    z.finish().unwrap();
    path
}

fn entries(root: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(root)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn an_entry_is_made_once_and_holds_what_the_master_needs() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("cache");
    let f = fmu(d.path(), "a", 1000);
    let first = cached(&f, &root, 1 << 20).unwrap();
    assert!(first.is_cached());
    let dir = first.path().to_path_buf();
    assert_eq!(std::fs::read(dir.join("resources/r.txt")).unwrap(), b"resource");
    assert!(!dir.join("documentation").exists());
    let ino = std::fs::metadata(dir.join("binaries/linux64/m.so")).unwrap().ino();
    let again = cached(&f, &root, 1 << 20).unwrap();
    assert_eq!(again.path(), dir);
    // Not unpacked again: the same file.
    assert_eq!(std::fs::metadata(dir.join("binaries/linux64/m.so")).unwrap().ino(), ino);
    assert_eq!(entries(&root).len(), 1, "{:?}", entries(&root));
}

#[test]
fn a_damaged_entry_is_detected_and_unpacked_again() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("cache");
    let f = fmu(d.path(), "a", 1000);
    let dir = cached(&f, &root, 1 << 20).unwrap().path().to_path_buf();
    let so = dir.join("binaries/linux64/m.so");
    let good = std::fs::read(&so).unwrap();
    // Same size, one byte changed.
    let mut bad = good.clone();
    bad[10] ^= 1;
    std::fs::write(&so, &bad).unwrap();
    assert!(verify(&dir).unwrap_err().contains("m.so"));
    let u = cached(&f, &root, 1 << 20).unwrap();
    assert_eq!(std::fs::read(u.path().join("binaries/linux64/m.so")).unwrap(), good);
    // A missing file and a spoilt manifest are caught too.
    std::fs::remove_file(u.path().join("resources/r.txt")).unwrap();
    assert!(verify(u.path()).is_err());
    drop(u);
    let u = cached(&f, &root, 1 << 20).unwrap();
    assert_eq!(std::fs::read(u.path().join("resources/r.txt")).unwrap(), b"resource");
    std::fs::write(u.path().join(MANIFEST), "garbage").unwrap();
    assert!(verify(u.path()).is_err());
    // Nothing left over beside the one entry.
    drop(u);
    let _u = cached(&f, &root, 1 << 20).unwrap();
    assert_eq!(entries(&root).len(), 1, "{:?}", entries(&root));
}

#[test]
fn the_least_recently_used_entries_no_run_holds_make_room() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("cache");
    let (a, b, c) = (fmu(d.path(), "a", 4000), fmu(d.path(), "b", 4000), fmu(d.path(), "c", 4000));
    let max = 9000; // two entries of about 4 kB
    let held = cached(&a, &root, max).unwrap();
    let b_dir = cached(&b, &root, max).unwrap().path().to_path_buf();
    // `a` is older than `b` but held by a run: `b` goes.
    let old = std::time::UNIX_EPOCH + std::time::Duration::from_secs(1);
    File::options().write(true).open(held.path().join(LOCK)).unwrap().set_modified(old).unwrap();
    let c_dir = cached(&c, &root, max).unwrap().path().to_path_buf();
    assert!(held.path().is_dir() && c_dir.is_dir());
    assert!(!b_dir.exists(), "{:?}", entries(&root));
    // Released, `a` is the least recently used one and gives way to `b`.
    drop(held);
    let b_again = cached(&b, &root, max).unwrap();
    assert!(b_again.path().is_dir() && c_dir.is_dir());
    assert_eq!(entries(&root).len(), 2, "{:?}", entries(&root));
}

#[test]
fn an_fmu_larger_than_the_cache_or_an_unusable_root_is_refused_with_the_reason() {
    let d = tempfile::tempdir().unwrap();
    let f = fmu(d.path(), "a", 5000);
    let e = cached(&f, &d.path().join("cache"), 1000).unwrap_err();
    assert!(e.contains("more than the limit of 1000") && e.contains(ENV_MAX), "{e}");
    assert!(entries(&d.path().join("cache")).is_empty());
    let file = d.path().join("plain");
    std::fs::write(&file, "x").unwrap();
    let e = cached(&f, &file.join("cache"), 1 << 20).unwrap_err();
    assert!(e.contains("cannot create it"), "{e}");
    let open = d.path().join("open");
    std::fs::create_dir(&open).unwrap();
    std::fs::set_permissions(&open, std::fs::Permissions::from_mode(0o777)).unwrap();
    let e = cached(&f, &open, 1 << 20).unwrap_err();
    assert!(e.contains("others may write"), "{e}");
}

#[test]
fn concurrent_unpacking_of_one_fmu_ends_with_one_intact_entry() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("cache");
    let f = fmu(d.path(), "a", 200_000);
    let dirs: Vec<PathBuf> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..4)
            .map(|_| s.spawn(|| cached(&f, &root, 1 << 30).map(|u| u.path().to_path_buf())))
            .collect();
        hs.into_iter().map(|h| h.join().unwrap().unwrap()).collect()
    });
    assert!(dirs.windows(2).all(|w| w[0] == w[1]), "{dirs:?}");
    assert!(verify(&dirs[0]).is_ok());
    assert_eq!(entries(&root).len(), 1, "{:?}", entries(&root));
}
