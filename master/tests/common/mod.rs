//! Shared helpers of the integration tests: the fixture FMU packed from the library cargo built
//! for these tests, and SSPs around it.
#![allow(dead_code)]

use cosim_master::modeldesc::{Value, VarType};
use cosim_master::ssp::{
    writer, ComponentDecl, ConnectionDecl, ConnectorDecl, LinearTransformation,
    ParameterAssignment, Scenario,
};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// `target/<profile>/deps/libfmu_fixture.so`, built as a dev-dependency next to this test.
pub fn fixture_so() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let so = exe.parent().expect("deps dir").join("libfmu_fixture.so");
    assert!(so.is_file(), "{} was not built", so.display());
    so
}

/// The fixture's model description declaring `canBeInstantiatedOnlyOncePerProcess`.
pub fn once_per_process_xml() -> String {
    let xml = fixture_xml().replace(
        "canBeInstantiatedOnlyOncePerProcess=\"false\"",
        "canBeInstantiatedOnlyOncePerProcess=\"true\"",
    );
    assert!(xml.contains("canBeInstantiatedOnlyOncePerProcess=\"true\""));
    xml
}

/// The fixture's model description, rendered from the variable table compiled into this test
/// (the same source and build as `fixture_so()`, so the GUIDs agree).
pub fn fixture_xml() -> String {
    fmi2_export::xml::model_description_xml(&fmu_fixture::SPEC.get().0)
}

pub fn zip(out: &Path, files: &[(&str, Vec<u8>)]) {
    let f = std::fs::File::create(out).unwrap();
    let mut z = zip::ZipWriter::new(f);
    // Stored: the tests' archives are written often and read once.
    let o =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for (n, d) in files {
        z.start_file(*n, o).unwrap();
        z.write_all(d).unwrap();
    }
    z.finish().unwrap();
}

/// An FMU with the given model description and binary (`None`: no binary).
pub fn make_fmu(out: &Path, xml: &str, so: Option<&Path>) -> PathBuf {
    let mut files = vec![("modelDescription.xml", xml.as_bytes().to_vec())];
    if let Some(so) = so {
        files.push(("binaries/linux64/fixture.so", std::fs::read(so).unwrap()));
    }
    zip(out, &files);
    out.to_path_buf()
}

pub fn fixture_fmu(dir: &Path) -> PathBuf {
    make_fmu(&dir.join("fixture.fmu"), &fixture_xml(), Some(&fixture_so()))
}

pub fn connector(name: &str, kind: &str, ty: VarType) -> ConnectorDecl {
    ConnectorDecl { name: name.into(), kind: kind.into(), ty: Some(ty), unit: None, line: 0 }
}

pub fn connection(a: &str, b: &str, t: Option<(f64, f64)>) -> ConnectionDecl {
    let (ae, ac) = a.split_once('.').unwrap();
    let (be, bc) = b.split_once('.').unwrap();
    ConnectionDecl {
        start_element: ae.into(),
        start_connector: ac.into(),
        end_element: be.into(),
        end_connector: bc.into(),
        transform: t.map(|(factor, offset)| LinearTransformation { factor, offset }),
        line: 0,
    }
}

pub fn param(c: &str, v: &str, x: f64) -> ParameterAssignment {
    ParameterAssignment {
        component: c.into(),
        variable: v.into(),
        value: Value::Real(x),
        origin: String::new(),
    }
}

/// Two fixture instances in a loop: a.x → b.u, b.y → a.u (× -0.5 + 0.25); a.k = 2, b.k = 3,
/// a.x0 = 1; plus c fed by b.y. 0 → 1 s in steps of 0.1.
pub fn loop_scenario() -> Scenario {
    let r = VarType::Real;
    let comp = |name: &str, cons: Vec<ConnectorDecl>| ComponentDecl {
        name: name.into(),
        source: "resources/fixture.fmu".into(),
        path: PathBuf::new(),
        connectors: cons,
        line: 0,
    };
    Scenario {
        name: "loop".into(),
        system_name: "root".into(),
        components: vec![
            comp("a", vec![connector("x", "output", r), connector("u", "input", r)]),
            comp("b", vec![connector("u", "input", r), connector("y", "output", r)]),
            comp("c", vec![connector("u", "input", r), connector("x", "output", r)]),
        ],
        connections: vec![
            connection("a.x", "b.u", None),
            connection("b.y", "a.u", Some((-0.5, 0.25))),
            connection("b.y", "c.u", None),
        ],
        parameters: vec![param("a", "k", 2.0), param("b", "k", 3.0), param("a", "x0", 1.0)],
        start_time: Some(0.0),
        stop_time: Some(1.0),
        step_size: Some(0.1),
        ..Default::default()
    }
}

pub fn write_scenario(dir: &Path, s: &Scenario) -> PathBuf {
    let fmu = fixture_fmu(dir);
    let out = dir.join(format!("{}.ssp", s.name));
    writer::write_ssp(&out, s, &[("resources/fixture.fmu".into(), fmu.as_path())]).unwrap();
    out
}

/// `cosim-master run` of [`loop_scenario`] (written into `dir`) with `extra` options; the
/// process output and the results file.
pub fn run_loop(dir: &Path, extra: &[&str]) -> (Output, PathBuf) {
    let ssp = write_scenario(dir, &loop_scenario());
    let out = dir.join("r.csv");
    let mut args = vec!["run", ssp.to_str().unwrap(), "-o", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    (cli(&args), out)
}

/// `cosim-master pack OUT --component NAME=FMU… ARGS…`.
pub fn pack_fixtures(out: &Path, fmu: &Path, names: &[&str], args: &[&str]) -> Output {
    let comps: Vec<String> = names.iter().map(|n| format!("{n}={}", fmu.display())).collect();
    let mut all = vec!["pack", out.to_str().unwrap()];
    for c in &comps {
        all.extend(["--component", c.as_str()]);
    }
    all.extend_from_slice(args);
    cli(&all)
}

pub fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cosim-master")).args(args).output().expect("run cosim-master")
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Parses a results CSV into the header and rows of numbers (non-numeric cells become NaN).
pub fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(str::to_string).collect();
    let rows =
        lines.map(|l| l.split(',').map(|c| c.parse().unwrap_or(f64::NAN)).collect()).collect();
    (header, rows)
}

/// The `cosim-master-<pid>-*` directories of this process in the temporary directory.
pub fn temp_dirs_of_this_process() -> usize {
    let prefix = format!("cosim-master-{}-", std::process::id());
    std::fs::read_dir(std::env::temp_dir())
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        .count()
}
