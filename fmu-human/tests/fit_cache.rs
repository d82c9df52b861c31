//! The cache of fitted muscle paths (`src/fit_cache.rs`): the fit it gives back is the fresh
//! fit bit for bit (a cold, a warm and no cache alike), a damaged entry is refused and fitted
//! again, and a fit of another grid, other coordinates or another model is another entry.

mod common;

use std::path::{Path, PathBuf};

use common::{bits, damaged, entry_of, load_model, reals, set_motion};
use fmi2_export::{Env, Instance, Status, Value};
use fmu_human::fit_cache;
use fmu_human::model_cache::{self, Outcome};
use fmu_human::muscle_vars::MUSCLES;
use fmu_human::osim::{self, surrogate::DEFAULT_SPACING, Muscles, OsimModel, PathSurrogate};
use fmu_human::variables::{spec, DEFAULT_COORDS};
use fmu_human::HumanModel;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources")
}

/// Rajagopal2016's model and muscle paths, and the tree indices of the default driven
/// coordinates.
fn rajagopal() -> (OsimModel, Muscles, Vec<usize>) {
    let (file, root) = osim::read_tree(&resources().join("Rajagopal2016.osim")).unwrap();
    let options = osim::MuscleOptions { skip_unsupported: false };
    let (model, muscles) =
        osim::tree_with_muscles(&root, &file, osim::Kinematics::OpenSim, options).unwrap();
    let names: Vec<&str> = model.tree.coordinates().iter().map(|c| c.name.as_str()).collect();
    let coords = DEFAULT_COORDS.iter().map(|c| names.iter().position(|n| n == c).unwrap());
    (model.clone(), muscles, coords.collect())
}

fn bytes_of(s: &PathSurrogate) -> Vec<u8> {
    postcard::to_stdvec(s).unwrap()
}

fn cached(
    m: &OsimModel,
    p: &Muscles,
    c: &[usize],
    h: f64,
    root: &Path,
) -> (PathSurrogate, Outcome) {
    let settings = Some((root.to_path_buf(), model_cache::DEFAULT_MAX_BYTES));
    fit_cache::fit(m, p, c, h, settings).unwrap()
}

#[test]
fn a_cached_fit_is_the_fresh_fit_bit_for_bit_and_another_grid_coordinates_or_model_miss() {
    let d = tempfile::tempdir().unwrap();
    let (model, paths, coords) = rajagopal();
    // The right leg only: half of the exact evaluations of the FMU's fit, the same code.
    let right = &coords[..3];
    let fresh = PathSurrogate::fit(&model, &paths, right, DEFAULT_SPACING).unwrap();
    let (cold, first) = cached(&model, &paths, right, DEFAULT_SPACING, d.path());
    assert!(matches!(first, Outcome::Stored { refused: None, .. }), "{first:?}");
    let (warm, second) = cached(&model, &paths, right, DEFAULT_SPACING, d.path());
    assert_eq!(second, Outcome::Hit(entry_of(&first)));
    assert_eq!(bytes_of(&cold), bytes_of(&fresh));
    assert_eq!(bytes_of(&warm), bytes_of(&fresh));
    let (off, none) = fit_cache::fit(&model, &paths, right, DEFAULT_SPACING, None).unwrap();
    assert_eq!((bytes_of(&off), none), (bytes_of(&fresh), Outcome::Off));
    // Another grid, other coordinates, another model: each its own entry, none a hit.
    let mut renamed = model.clone();
    renamed.name.push('x');
    let others: [(&OsimModel, &[usize], f64); 3] = [
        (&model, right, 2.0 * DEFAULT_SPACING),
        (&model, &coords[..2], DEFAULT_SPACING),
        (&renamed, right, 2.0 * DEFAULT_SPACING),
    ];
    let mut entries = vec![entry_of(&first)];
    for (m, c, h) in others {
        let (sur, o) = cached(m, &paths, c, h, d.path());
        assert!(matches!(o, Outcome::Stored { refused: None, .. }), "{c:?} at {h}: {o:?}");
        assert_eq!(bytes_of(&sur), bytes_of(&PathSurrogate::fit(m, &paths, c, h).unwrap()));
        entries.push(entry_of(&o));
    }
    entries.sort();
    entries.dedup();
    assert_eq!(entries.len(), 4, "{entries:?}");
}

#[test]
fn a_damaged_fit_entry_is_refused_fitted_again_and_replaced() {
    let d = tempfile::tempdir().unwrap();
    let (model, paths, coords) = rajagopal();
    // The ankles alone, on a coarse grid: a cheap fit.
    let (ankles, h) = ([coords[2], coords[5]], 4.0 * DEFAULT_SPACING);
    let (fresh, o) = cached(&model, &paths, &ankles, h, d.path());
    let entry = entry_of(&o);
    let good = std::fs::read(&entry).unwrap();
    // A whole entry of another fit (the right ankle alone) under this one's name.
    let (_, o) = cached(&model, &paths, &ankles[..1], h, &d.path().join("other"));
    let other = std::fs::read(entry_of(&o)).unwrap();
    for (what, bytes) in damaged(&good, good.len() - 9, other) {
        std::fs::write(&entry, &bytes).unwrap();
        let (sur, o) = cached(&model, &paths, &ankles, h, d.path());
        assert_eq!(bytes_of(&sur), bytes_of(&fresh), "{what}");
        let Outcome::Stored { refused: Some(why), .. } = &o else { panic!("{what}: {o:?}") };
        assert!(!why.is_empty(), "{what}");
        assert!(fit_cache::describe(&o).contains("refused"), "{what}");
        assert_eq!(std::fs::read(&entry).unwrap(), good, "{what}: the entry is rewritten");
        let again = cached(&model, &paths, &ankles, h, d.path()).1;
        assert_eq!(again, Outcome::Hit(entry.clone()), "{what}");
    }
}

/// The log an instance writes, shared with the test.
type LogLines = std::sync::Arc<std::sync::Mutex<Vec<String>>>;

/// The activations and path lengths of 20 steps of the test motion (`muscles = 2`,
/// `muscle_paths = 1`) on Rajagopal2016, and the instance's log.
fn run_fitted() -> (Vec<u64>, String) {
    let log = LogLines::default();
    let sink = log.clone();
    let logger =
        Box::new(move |_s: Status, _c: &str, m: &str| sink.lock().unwrap().push(m.to_string()));
    let env = Env { instance_name: "human".into(), resources: Some(resources()) };
    let mut inst =
        Instance::<HumanModel>::instantiate("human", &spec().guid, env, Some(logger), true)
            .unwrap();
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    for (name, v) in [("muscles", 2), ("muscle_paths", 1)] {
        assert_eq!(inst.set(&[spec().vr(name)], vec![Value::Integer(v)]), Status::Ok);
    }
    set_motion(&mut inst, 0.0);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let names: Vec<String> = ["activation", "mtu_length", "mtu_speed"]
        .iter()
        .flat_map(|w| MUSCLES.iter().map(move |m| format!("{w}_{m}")))
        .collect();
    let (h, mut out) = (0.01, Vec::new());
    for i in 0..20 {
        set_motion(&mut inst, i as f64 * h);
        assert_eq!(inst.do_step(i as f64 * h, h, true), Status::Ok);
        out.extend(bits(&reals(&mut inst, &names)));
    }
    let text = log.lock().unwrap().join("\n");
    (out, text)
}

/// The only test of this binary that sets the cache's variable (the others pass their
/// settings).
#[test]
fn the_fmu_gives_the_same_bits_with_the_cache_cold_warm_and_off() {
    let d = tempfile::tempdir().unwrap();
    std::env::set_var(model_cache::ENV_DIR, "off");
    let (off, log) = run_fitted();
    assert!(log.contains("paths fitted (") && log.contains("fitted paths not cached"), "{log}");
    std::env::set_var(model_cache::ENV_DIR, d.path());
    let (cold, log) = run_fitted();
    assert!(log.contains("paths fitted (") && log.contains("fitted paths kept in"), "{log}");
    let (warm, log) = run_fitted();
    assert!(!log.contains("paths fitted (") && log.contains("read from the cache"), "{log}");
    std::env::remove_var(model_cache::ENV_DIR);
    assert_eq!(cold, off);
    assert_eq!(warm, off);
    let fits = std::fs::read_dir(d.path()).unwrap().flatten();
    let fits = fits.filter(|e| e.file_name().to_string_lossy().ends_with(".fit")).count();
    assert_eq!(fits, 1);
}

#[test]
fn fits_and_parsed_models_share_the_bound_the_least_recently_used_going_first() {
    let d = tempfile::tempdir().unwrap();
    let (model, paths, coords) = rajagopal();
    let (ankles, h) = ([coords[2], coords[5]], 4.0 * DEFAULT_SPACING);
    let file = resources().join("builtin_75kg_175cm.osim");
    let kin = osim::Kinematics::OpenSim;
    // The two entries' sizes, in a root of their own.
    let scratch = d.path().join("sizes");
    let size = |o: &Outcome| std::fs::metadata(entry_of(o)).unwrap().len();
    let fit_size = size(&cached(&model, &paths, &ankles, h, &scratch).1);
    let settings = Some((scratch, 1 << 30));
    let model_size = size(&load_model(&file, kin, settings).1);
    // A bound that holds either entry, not both.
    let (root, max) = (d.path().join("cache"), fit_size.max(model_size) + 1);
    let settings = || Some((root.clone(), max));
    let kept = load_model(&file, kin, settings()).1;
    let fitted = fit_cache::fit(&model, &paths, &ankles, h, settings()).unwrap().1;
    assert!(matches!(fitted, Outcome::Stored { .. }), "{fitted:?}");
    assert!(!entry_of(&kept).exists() && entry_of(&fitted).exists());
    let again = load_model(&file, kin, settings()).1;
    assert!(matches!(again, Outcome::Stored { .. }), "{again:?}");
    assert!(entry_of(&again).exists() && !entry_of(&fitted).exists());
}
