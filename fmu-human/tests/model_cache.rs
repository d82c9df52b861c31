//! The cache of parsed models (`src/model_cache.rs`): the model it gives back is the file's,
//! bit for bit, whatever state the cache is in (cold, warm, a damaged entry, concurrent
//! writers, no room, no directory).

mod common;

use common::{damaged, entry_of, load_model};
use fmu_human::model_cache::{self, Outcome, ENV_MAX};
use fmu_human::osim::{self, Kinematics, OsimModel};
use std::path::{Path, PathBuf};

fn resource(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("resources").join(name)
}

fn load(path: &Path, root: &Path, max: u64) -> (OsimModel, Outcome) {
    load_model(path, Kinematics::OpenSim, Some((root.to_path_buf(), max)))
}

/// The files in `root`, sorted by name.
fn listing(root: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(root)
        .map(|r| r.flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect())
        .unwrap_or_default();
    v.sort();
    v
}

#[test]
fn rajagopal_from_the_cache_is_the_parsed_model_bit_for_bit() {
    let d = tempfile::tempdir().unwrap();
    let file = resource("Rajagopal2016.osim");
    for kin in [Kinematics::OpenSim, Kinematics::Exact] {
        let reference = osim::load_with(&file, kin).unwrap();
        let settings = Some((d.path().to_path_buf(), model_cache::DEFAULT_MAX_BYTES));
        let (cold, first) = load_model(&file, kin, settings.clone());
        assert!(matches!(first, Outcome::Stored { refused: None, .. }), "{first:?}");
        let (warm, second) = load_model(&file, kin, settings);
        assert_eq!(second, Outcome::Hit(entry_of(&first)));
        // Equal as values, and the same bytes when serialized (every f64's bits).
        assert_eq!(cold, reference);
        assert_eq!(warm, reference);
        assert_eq!(postcard::to_stdvec(&warm).unwrap(), postcard::to_stdvec(&reference).unwrap());
    }
    // One entry per kinematics option.
    assert_eq!(listing(d.path()).len(), 2, "{:?}", listing(d.path()));
    let (_, off) = load_model(&file, Kinematics::OpenSim, None);
    assert_eq!(off, Outcome::Off);
}

#[test]
fn a_damaged_entry_is_refused_the_file_parsed_again_and_the_entry_replaced() {
    let d = tempfile::tempdir().unwrap();
    let file = resource("builtin_75kg_175cm.osim");
    let reference = osim::load(&file).unwrap();
    let (_, o) = load(&file, d.path(), 1 << 20);
    let entry = entry_of(&o);
    let good = std::fs::read(&entry).unwrap();
    let other = {
        let other_file = d.path().join("other.osim");
        std::fs::copy(&file, &other_file).unwrap();
        let (_, o) = load(&other_file, &d.path().join("other"), 1 << 20);
        std::fs::read(entry_of(&o)).unwrap()
    };
    for (what, bytes) in damaged(&good, good.len() - 1, other) {
        std::fs::write(&entry, &bytes).unwrap();
        let (model, o) = load(&file, d.path(), 1 << 20);
        assert_eq!(model, reference, "{what}");
        let Outcome::Stored { refused: Some(why), .. } = &o else { panic!("{what}: {o:?}") };
        assert!(!why.is_empty(), "{what}");
        assert_eq!(std::fs::read(&entry).unwrap(), good, "{what}: the entry is rewritten");
        assert_eq!(load(&file, d.path(), 1 << 20).1, Outcome::Hit(entry.clone()), "{what}");
    }
}

#[test]
fn concurrent_readers_and_writers_all_get_the_model_and_leave_one_whole_entry() {
    let d = tempfile::tempdir().unwrap();
    let file = resource("builtin_75kg_175cm.osim");
    let reference = osim::load(&file).unwrap();
    let start = std::sync::Barrier::new(4);
    let models: Vec<OsimModel> = std::thread::scope(|s| {
        let runs: Vec<_> = (0..4)
            .map(|_| {
                s.spawn(|| {
                    start.wait();
                    (0..5).map(|_| load(&file, d.path(), 1 << 20).0).collect::<Vec<_>>()
                })
            })
            .collect();
        runs.into_iter().flat_map(|r| r.join().unwrap()).collect()
    });
    assert_eq!(models.len(), 20);
    assert!(models.iter().all(|m| *m == reference));
    // No temporary file is left, and the one entry is whole.
    let files = listing(d.path());
    assert_eq!(files.len(), 1, "{files:?}");
    assert!(files[0].ends_with(".model"), "{files:?}");
    assert!(matches!(load(&file, d.path(), 1 << 20).1, Outcome::Hit(_)));
}

#[test]
fn no_room_or_no_directory_leaves_the_model_parsed_as_without_the_cache() {
    let d = tempfile::tempdir().unwrap();
    let file = resource("builtin_75kg_175cm.osim");
    let reference = osim::load(&file).unwrap();
    // A bound smaller than the entry (standing in for a full disk).
    let small = d.path().join("small");
    let (model, o) = load(&file, &small, 100);
    assert_eq!(model, reference);
    let Outcome::NotStored(why) = &o else { panic!("{o:?}") };
    assert!(why.contains(ENV_MAX) && why.contains("small"), "{why}");
    assert!(listing(&small).is_empty(), "{:?}", listing(&small));
    // A root that cannot be made (a file is in the way).
    let plain = d.path().join("plain");
    std::fs::write(&plain, b"x").unwrap();
    let (model, o) = load(&file, &plain.join("cache"), 1 << 20);
    assert_eq!(model, reference);
    let Outcome::NotStored(why) = &o else { panic!("{o:?}") };
    assert!(why.contains("cannot create it"), "{why}");
    // A root others may write to is not used.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let open = d.path().join("open");
        std::fs::create_dir(&open).unwrap();
        std::fs::set_permissions(&open, std::fs::Permissions::from_mode(0o777)).unwrap();
        let (model, o) = load(&file, &open, 1 << 20);
        assert_eq!(model, reference);
        let Outcome::NotStored(why) = &o else { panic!("{o:?}") };
        assert!(why.contains("others may write"), "{why}");
        assert!(listing(&open).is_empty());
    }
}

#[test]
fn the_cache_holds_at_most_its_bound_the_least_recently_used_going_first() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("cache");
    let text = std::fs::read(resource("builtin_75kg_175cm.osim")).unwrap();
    // Three files with the same content are three entries (the name is part of the key).
    let files: Vec<PathBuf> = (0..3)
        .map(|i| {
            let p = d.path().join(format!("m{i}.osim"));
            std::fs::write(&p, &text).unwrap();
            p
        })
        .collect();
    let (_, o) = load(&files[0], &root, 1 << 20);
    let size = std::fs::metadata(entry_of(&o)).unwrap().len();
    let max = size * 5 / 2;
    let e1 = entry_of(&load(&files[1], &root, max).1);
    // m0 is used again, so m1 is the least recently used when m2 needs room.
    std::thread::sleep(std::time::Duration::from_millis(20));
    assert!(matches!(load(&files[0], &root, max).1, Outcome::Hit(_)));
    let e2 = entry_of(&load(&files[2], &root, max).1);
    assert_eq!(listing(&root).len(), 2, "{:?}", listing(&root));
    assert!(!e1.exists() && e2.exists());
    assert!(matches!(load(&files[0], &root, max).1, Outcome::Hit(_)));
}

#[test]
fn the_settings_come_from_the_environment_and_a_bad_bound_is_an_error_naming_it() {
    // The only test of this binary that reads or sets these variables.
    std::env::set_var(model_cache::ENV_DIR, "/some/dir");
    std::env::set_var(ENV_MAX, "1000");
    assert_eq!(model_cache::settings(), Ok(Some((PathBuf::from("/some/dir"), 1000))));
    std::env::set_var(ENV_MAX, "lots");
    let e = model_cache::settings().unwrap_err();
    assert!(e.contains(ENV_MAX) && e.contains("lots"), "{e}");
    std::env::set_var(model_cache::ENV_DIR, "off");
    assert_eq!(model_cache::settings(), Ok(None));
    std::env::remove_var(model_cache::ENV_DIR);
    std::env::remove_var(ENV_MAX);
    std::env::set_var("XDG_CACHE_HOME", "/xdg");
    let (root, max) = model_cache::settings().unwrap().unwrap();
    assert_eq!(
        (root, max),
        (PathBuf::from("/xdg/exo-cosim/models"), model_cache::DEFAULT_MAX_BYTES)
    );
}

#[test]
fn a_copy_of_the_file_in_another_folder_finds_the_entry_under_the_name_it_was_written_as() {
    // A master unpacks the FMU into a new folder every run: the resource's name, not the
    // folder, keys the entry, so the second copy reads what the first one kept.
    let (d, a, b) =
        (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let source = resource("builtin_75kg_175cm.osim");
    let settings = Some((d.path().to_path_buf(), 1 << 20));
    let mut outcomes = Vec::new();
    for folder in [a.path(), b.path()] {
        let copy = folder.join("model.osim");
        std::fs::copy(&source, &copy).unwrap();
        let (model, o) =
            model_cache::load_named(&copy, "model.osim", Kinematics::OpenSim, settings.clone())
                .unwrap();
        let off = model_cache::load_named(&copy, "model.osim", Kinematics::OpenSim, None).unwrap();
        assert_eq!(postcard::to_stdvec(&model).unwrap(), postcard::to_stdvec(&off.0).unwrap());
        outcomes.push(o);
    }
    assert!(matches!(outcomes[0], Outcome::Stored { refused: None, .. }), "{:?}", outcomes[0]);
    assert_eq!(outcomes[1], Outcome::Hit(entry_of(&outcomes[0])));
    assert_eq!(listing(d.path()).len(), 1, "{:?}", listing(d.path()));
}

#[cfg(unix)]
#[test]
fn an_entry_others_could_have_planted_is_not_read() {
    use std::os::unix::fs::PermissionsExt;
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("models");
    let file = resource("builtin_75kg_175cm.osim");
    let (_, kept) = load(&file, &root, 1 << 20);
    let entry = entry_of(&kept);
    let mode =
        |p: &Path, m: u32| std::fs::set_permissions(p, std::fs::Permissions::from_mode(m)).unwrap();
    // A root others may write to: its entries are not read (nor written).
    mode(&root, 0o777);
    let (_, o) = load(&file, &root, 1 << 20);
    assert!(matches!(o, Outcome::NotStored(_)), "{o:?}");
    mode(&root, 0o700);
    // An entry others may write to, or a link in place of an entry: refused, replaced.
    mode(&entry, 0o666);
    let (_, o) = load(&file, &root, 1 << 20);
    assert!(matches!(&o, Outcome::Stored { refused: Some(_), .. }), "{o:?}");
    let elsewhere = d.path().join("elsewhere");
    std::fs::rename(&entry, &elsewhere).unwrap();
    std::os::unix::fs::symlink(&elsewhere, &entry).unwrap();
    let (model, o) = load(&file, &root, 1 << 20);
    assert!(matches!(&o, Outcome::Stored { refused: Some(_), .. }), "{o:?}");
    assert_eq!(model, osim::load(&file).unwrap());
    assert!(!std::fs::symlink_metadata(&entry).unwrap().file_type().is_symlink());
}
