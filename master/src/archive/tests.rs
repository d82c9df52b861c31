use super::*;
use std::io::Write;

fn zip_with(path: &Path, files: &[(&str, Vec<u8>)], method: zip::CompressionMethod) {
    let mut z = zip::ZipWriter::new(File::create(path).unwrap());
    let o = zip::write::SimpleFileOptions::default().compression_method(method);
    for (n, d) in files {
        z.start_file(*n, o).unwrap();
        z.write_all(d).unwrap();
    }
    z.finish().unwrap();
}

const LIMITS: Limits = Limits { total_bytes: 10 << 20, entries: 10, ratio: 1000 };

#[test]
fn total_size_is_bounded_by_the_bytes_inflated() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("big.ssp");
    // 3 × 4 MiB of zeros: 12 MiB against a 10 MiB limit (each entry is under the ratio floor
    // check's reach only after 1 MiB, and zeros deflate ~1000:1, so use Stored).
    let files: Vec<(&str, Vec<u8>)> =
        ["a.bin", "b.bin", "c.bin"].iter().map(|n| (*n, vec![0u8; 4 << 20])).collect();
    zip_with(&p, &files, zip::CompressionMethod::Stored);
    let mut z = Archive::open(&p, LIMITS).unwrap();
    let out = tempfile::tempdir().unwrap();
    let e = z.extract(out.path(), &mut |_| true).unwrap_err().to_string();
    assert!(e.contains("big.ssp") && e.contains("\"c.bin\"") && e.contains(ENV_TOTAL), "{e}");
    // Only what is selected counts.
    let mut z = Archive::open(&p, LIMITS).unwrap();
    assert_eq!(z.extract(out.path(), &mut |r| r != Path::new("c.bin")).unwrap(), 2);
}

#[test]
fn entry_count_and_compression_ratio_are_bounded() {
    let d = tempfile::tempdir().unwrap();
    let many = d.path().join("many.fmu");
    let names: Vec<String> = (0..11).map(|i| format!("f{i}")).collect();
    let files: Vec<(&str, Vec<u8>)> = names.iter().map(|n| (n.as_str(), vec![1])).collect();
    zip_with(&many, &files, zip::CompressionMethod::Stored);
    let e = Archive::open(&many, LIMITS).err().unwrap().to_string();
    assert!(e.contains("many.fmu") && e.contains("11 entries") && e.contains(ENV_ENTRIES), "{e}");

    // 8 MiB of zeros deflate to ~8 KB: a ratio over 1000, stopped once past the floor.
    let bomb = d.path().join("bomb.ssp");
    zip_with(&bomb, &[("zeros", vec![0u8; 8 << 20])], zip::CompressionMethod::Deflated);
    let mut z = Archive::open(&bomb, LIMITS).unwrap();
    let out = tempfile::tempdir().unwrap();
    let e = z.extract(out.path(), &mut |_| true).unwrap_err().to_string();
    assert!(e.contains("bomb.ssp") && e.contains("\"zeros\"") && e.contains("ratio"), "{e}");
    // Refused from the declared size, before a byte is written.
    assert!(e.contains("declare 8388608"), "{e}");
    assert_eq!(std::fs::metadata(out.path().join("zeros")).map(|m| m.len()).unwrap_or(0), 0);
    // The same file is accepted with a higher ratio limit.
    let mut z = Archive::open(&bomb, Limits { ratio: 100_000, ..LIMITS }).unwrap();
    assert_eq!(z.extract(out.path(), &mut |_| true).unwrap(), 1);
    assert_eq!(std::fs::metadata(out.path().join("zeros")).unwrap().len(), 8 << 20);
}

#[test]
fn entries_leaving_the_directory_are_refused() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("slip.ssp");
    zip_with(&p, &[("../../evil.txt", b"x".to_vec())], zip::CompressionMethod::Stored);
    let mut z = Archive::open(&p, LIMITS).unwrap();
    let out = tempfile::tempdir().unwrap();
    let e = z.extract(out.path(), &mut |_| true).unwrap_err().to_string();
    assert!(e.contains("slip.ssp") && e.contains("points outside the archive"), "{e}");
    assert_eq!(normalize(Path::new("./resources/./a.fmu")), Some(PathBuf::from("resources/a.fmu")));
    assert_eq!(normalize(Path::new("resources/../../a")), None);
}

#[test]
fn an_fmu_is_unpacked_without_what_the_master_does_not_use() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("m.fmu");
    let files = vec![
        ("modelDescription.xml", b"<x/>".to_vec()),
        ("binaries/linux64/m.so", b"elf".to_vec()),
        ("binaries/win64/m.dll", b"pe".to_vec()),
        ("resources/data/a.txt", b"a".to_vec()),
        ("documentation/index.html", b"doc".to_vec()),
        ("sources/m.c", b"c".to_vec()),
    ];
    zip_with(&p, &files, zip::CompressionMethod::Deflated);
    let dir = unpack_fmu(&p).unwrap();
    let name = dir.path().file_name().unwrap().to_str().unwrap().to_string();
    assert_eq!(owner_pid(&name), Some(std::process::id()), "{name}");
    for (f, there) in [
        ("modelDescription.xml", true),
        ("binaries/linux64/m.so", true),
        ("resources/data/a.txt", true),
        ("binaries/win64/m.dll", false),
        ("documentation/index.html", false),
        ("sources/m.c", false),
    ] {
        assert_eq!(dir.path().join(f).is_file(), there, "{f}");
    }
}

/// A child that has exited: its pid names a dead process (unless reused at once).
fn dead_pid() -> u32 {
    let mut child = std::process::Command::new("true").spawn().unwrap();
    let dead = child.id();
    child.wait().unwrap();
    dead
}

#[test]
fn stale_directories_of_dead_processes_are_removed() {
    let parent = tempfile::tempdir().unwrap();
    let dead = dead_pid();
    let me = std::process::id();
    let stale = parent.path().join(format!("cosim-master-{dead}-abc"));
    let mine = parent.path().join(format!("cosim-master-{me}-abc"));
    let other = parent.path().join("cosim-master-notapid");
    for d in [&stale, &mine, &other] {
        std::fs::create_dir_all(d.join("resources")).unwrap();
    }
    let removed = remove_stale_temp_dirs(parent.path());
    assert_eq!(removed, vec![stale.clone()]);
    assert!(!stale.exists() && mine.exists() && other.exists());
    assert_eq!(owner_pid("cosim-master-12-x"), Some(12));
    assert_eq!(owner_pid("cosim-master-12-"), None);
    assert_eq!(owner_pid("cosim-master-x1-y"), None);
}

#[test]
fn sources_extracted_from_an_ssp_have_their_digest_noted_while_still_as_written() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("s.ssp");
    let fmu: Vec<u8> = (0..200_000u32).map(|i| (i * 7 % 251) as u8).collect();
    zip_with(
        &p,
        &[("SystemStructure.ssd", b"<x/>".to_vec()), ("resources/a.fmu", fmu.clone())],
        zip::CompressionMethod::Stored,
    );
    let mut z = Archive::open(&p, LIMITS).unwrap();
    let out = tempfile::tempdir().unwrap();
    let a = out.path().join("resources/a.fmu");
    assert_eq!(
        extract_sources(&mut z, out.path(), [a.as_path()].into_iter(), &|_, _| None, None).unwrap(),
        1
    );
    let digest = XxHash3_128::oneshot(&fmu);
    assert_eq!(extracted_digest(&a), Some((digest, fmu.len() as u64)));
    // Not for other files, nor once the file is no longer the one written.
    assert_eq!(extracted_digest(&out.path().join("SystemStructure.ssd")), None);
    std::fs::write(&a, b"other").unwrap();
    assert_eq!(extracted_digest(&a), None);
}

#[test]
fn a_source_the_cache_holds_is_not_written_and_is_written_from_the_archive_when_needed() {
    let d = tempfile::tempdir().unwrap();
    let fmu: Vec<u8> = (0..200_000u32).map(|i| (i * 11 % 241) as u8).collect();
    let (p, _out, a, hash) = deferred_source(d.path(), &fmu);
    // The entry found when the scenario was opened goes to the first load, once.
    assert!(deferred::take_held(&a).is_some_and(|u| u.path().join("entry").is_file()));
    assert!(deferred::take_held(&a).is_none() && deferred::exists(&a));
    assert!(!a.exists() && deferred::exists(&a));
    assert_eq!(extracted_digest(&a), Some(hash));
    // Opening it as an archive writes it first, with the bytes that were hashed (these are
    // not a zip archive: the error comes from reading the file written).
    let e = Archive::open(&a, LIMITS).err().unwrap().to_string();
    assert!(e.contains("not a zip archive"), "{e}");
    assert_eq!(std::fs::read(&a).unwrap(), fmu);
    assert_eq!(extracted_digest(&a), Some(hash));
    deferred::materialize(&a).unwrap();
    assert_eq!(std::fs::read(&a).unwrap(), fmu);
    // An archive changed after the scenario was opened is an error naming the entry.
    let b = tempfile::tempdir().unwrap();
    let ab = b.path().join("resources/a.fmu");
    let mut z = Archive::open(&p, LIMITS).unwrap();
    extract_sources(&mut z, b.path(), [ab.as_path()].into_iter(), &held(hash), None).unwrap();
    zip_with(&p, &[("resources/a.fmu", b"other".to_vec())], zip::CompressionMethod::Stored);
    let e = deferred::materialize(&ab).unwrap_err().to_string();
    assert!(e.contains("s.ssp") && e.contains("resources/a.fmu") && e.contains("changed"), "{e}");
    assert!(!ab.exists());
    // Once its scenario's directory is gone, so is the source.
    drop(b);
    assert!(!deferred::exists(&ab));
}

#[test]
fn a_deferred_source_whose_write_fails_reports_that_failure_again_when_retried() {
    let d = tempfile::tempdir().unwrap();
    let fmu: Vec<u8> = (0..50_000u32).map(|i| (i * 7 % 251) as u8).collect();
    let (_ssp, _out, a, hash) = deferred_source(d.path(), &fmu);
    // A directory where the file goes: the write fails, and fails the same way once more (the
    // source is still known, not "file not found").
    std::fs::create_dir(&a).unwrap();
    let first = deferred::materialize(&a).unwrap_err().to_string();
    assert!(first.contains("a.fmu") && first.to_lowercase().contains("directory"), "{first}");
    assert!(deferred::exists(&a));
    assert_eq!(deferred::materialize(&a).unwrap_err().to_string(), first);
    assert_eq!(extracted_digest(&a), Some(hash));
    // Once the way is clear the retry writes the bytes that were hashed.
    std::fs::remove_dir(&a).unwrap();
    deferred::materialize(&a).unwrap();
    assert_eq!(std::fs::read(&a).unwrap(), fmu);
    assert_eq!(extracted_digest(&a), Some(hash));
}

/// An `.ssp` in `dir` holding `fmu` as `resources/a.fmu`, its sources extracted with the
/// cache holding that FMU: the `.ssp`, the scenario's directory, the deferred source's path
/// and the FMU's digest and length.
fn deferred_source(dir: &Path, fmu: &[u8]) -> (PathBuf, tempfile::TempDir, PathBuf, (u128, u64)) {
    let p = dir.join("s.ssp");
    let entries = [("SystemStructure.ssd", b"<x/>".to_vec()), ("resources/a.fmu", fmu.to_vec())];
    zip_with(&p, &entries, zip::CompressionMethod::Deflated);
    let mut z = Archive::open(&p, LIMITS).unwrap();
    let out = tempfile::tempdir().unwrap();
    let a = out.path().join("resources/a.fmu");
    let hash = (XxHash3_128::oneshot(fmu), fmu.len() as u64);
    assert_eq!(
        extract_sources(&mut z, out.path(), [a.as_path()].into_iter(), &held(hash), None).unwrap(),
        1
    );
    (p, out, a, hash)
}

/// A stand-in for the FMU cache that holds the FMU of `hash` only: an entry (a temporary
/// directory with a file `entry`) for it, none for any other.
fn held(hash: (u128, u64)) -> impl Fn(u128, u64) -> Option<crate::fmu::cache::Unpacked> {
    move |d, n| {
        ((d, n) == hash).then(|| {
            let t = tempfile::tempdir().unwrap();
            std::fs::write(t.path().join("entry"), b"").unwrap();
            crate::fmu::cache::Unpacked::Temp(t)
        })
    }
}

#[test]
fn a_later_opening_takes_the_sources_digests_from_the_memo_while_the_ssp_is_unchanged() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("cache");
    let p = d.path().join("s.ssp");
    let fmu: Vec<u8> = (0..100_000u32).map(|i| (i * 13 % 239) as u8).collect();
    let entries = [("SystemStructure.ssd", b"<x/>".to_vec()), ("resources/a.fmu", fmu.clone())];
    zip_with(&p, &entries, zip::CompressionMethod::Deflated);
    let hash = (XxHash3_128::oneshot(&fmu), fmu.len() as u64);
    // Whether the source was deferred (the cache "holds" only `hash`), and its noted digest.
    let open = || {
        let mut z = Archive::open(&p, LIMITS).unwrap();
        let out = tempfile::tempdir().unwrap();
        let a = out.path().join("resources/a.fmu");
        let src = [a.as_path()].into_iter();
        extract_sources(&mut z, out.path(), src, &held(hash), Some(&root)).unwrap();
        (!a.exists(), extracted_digest(&a))
    };
    assert_eq!(open(), (true, Some(hash)));
    let memos: Vec<_> = std::fs::read_dir(root.join("ssp-digests")).unwrap().flatten().collect();
    assert_eq!(memos.len(), 1);
    let memo = memos[0].path();
    let text = std::fs::read_to_string(&memo).unwrap();
    assert!(text.contains(&format!("{:032x} {} resources/a.fmu", hash.0, hash.1)), "{text}");
    // The memo is what the next opening goes by: with another digest in it, the cache does
    // not hold the FMU and the source is written (its noted digest the bytes' own).
    std::fs::write(&memo, text.replace(&format!("{:032x}", hash.0), &format!("{:032x}", 7)))
        .unwrap();
    assert_eq!(open(), (false, Some(hash)));
    // An `.ssp` written again (here its entries stored, so that its size differs whatever
    // the clock's resolution) is another file for the memo: hashed afresh, the memo rewritten.
    zip_with(&p, &entries, zip::CompressionMethod::Stored);
    assert_eq!(open(), (true, Some(hash)));
    assert!(std::fs::read_to_string(&memo).unwrap().contains(&format!("{:032x}", hash.0)));
}

#[test]
fn the_start_up_sweep_runs_again_only_after_its_interval() {
    let parent = tempfile::tempdir().unwrap();
    let dead = dead_pid();
    let stale = |tag: &str| parent.path().join(format!("cosim-master-{dead}-{tag}"));
    let hour = std::time::Duration::from_secs(3600);
    std::fs::create_dir(stale("a")).unwrap();
    // No stamp yet: a sweep, which leaves the stamp.
    assert_eq!(remove_stale_temp_dirs_now_and_then(parent.path(), hour), vec![stale("a")]);
    assert!(parent.path().join(STAMP).is_file());
    // Within the interval: no sweep, the new stale directory stays.
    std::fs::create_dir(stale("b")).unwrap();
    assert!(remove_stale_temp_dirs_now_and_then(parent.path(), hour).is_empty());
    assert!(stale("b").exists());
    // Past it (an interval of zero): swept again.
    let zero = std::time::Duration::ZERO;
    assert_eq!(remove_stale_temp_dirs_now_and_then(parent.path(), zero), vec![stale("b")]);
    // A stamp from the future (a clock set back) does not stop the sweep.
    std::fs::create_dir(stale("c")).unwrap();
    let later = std::time::SystemTime::now() + 2 * hour;
    File::options()
        .write(true)
        .open(parent.path().join(STAMP))
        .unwrap()
        .set_modified(later)
        .unwrap();
    assert_eq!(remove_stale_temp_dirs_now_and_then(parent.path(), hour), vec![stale("c")]);
}
