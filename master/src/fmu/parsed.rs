//! The parsed model description of a cached FMU, kept beside it in its cache entry
//! (`.modelinfo`), so that a run does not parse the same `modelDescription.xml` again: the
//! human FMU's (0.6 MB, ~2,000 variables) takes several milliseconds to parse, a few percent
//! of that to read back.
//!
//! The file holds [`FORMAT`], the XXH3-128 digest of the `modelDescription.xml` it was parsed
//! from, and the [`ModelInfo`] in postcard, but for the ModelStructure's dependency lists
//! (the human's ~30,000 indices), which follow the postcard as plain little-endian `u32`s
//! ([`pack_dependencies`]): read back in a tight loop, not one serde visit an index. It is
//! used only when the format and the digest of
//! the document read now both match; anything else (another master version, a damaged or
//! foreign file, a document that changed) parses the document again and rewrites the file
//! (written to a private name, then renamed: concurrent runs never see half of one). Without
//! the cache, or when the entry cannot be written, the document is parsed every time.

use super::cache::Unpacked;
use crate::error::Error;
use crate::modeldesc::{ModelInfo, Unknown};
use std::path::Path;
use twox_hash::XxHash3_128;

/// Names the layout of [`ModelInfo`]: bump it with any change to that struct or its fields'
/// types (an old file then fails the check and is rewritten).
pub const FORMAT: &str = "cosim-master modelinfo 2";
const FILE: &str = ".modelinfo";

/// What the file holds.
#[derive(serde::Serialize, serde::Deserialize)]
struct Kept {
    format: String,
    digest: u128,
    model: ModelInfo,
}

/// The model description `xml` of the FMU unpacked at `dir` (named `file` in errors):
/// read back from the cache entry when it was parsed before, else parsed (and kept).
pub fn model_info(dir: &Unpacked, xml: &str, file: &str) -> Result<ModelInfo, Error> {
    let parse = || ModelInfo::parse(xml, &format!("{file}/modelDescription.xml"));
    if !dir.is_cached() {
        return parse();
    }
    let path = dir.path().join(FILE);
    let digest = XxHash3_128::oneshot(xml.as_bytes());
    if let Some(model) = read(&path, digest) {
        return Ok(model);
    }
    let model = parse()?;
    keep(&path, Kept { format: FORMAT.into(), digest, model: model.clone() });
    Ok(model)
}

fn read(path: &Path, digest: u128) -> Option<ModelInfo> {
    let bytes = std::fs::read(path).ok()?;
    let (kept, tail): (Kept, &[u8]) = postcard::take_from_bytes(&bytes).ok()?;
    let mut model = (kept.format == FORMAT && kept.digest == digest).then_some(kept.model)?;
    unpack_dependencies(&mut model, tail)?;
    Some(model)
}

/// The unknowns of `model`, outputs first, then initial unknowns.
fn unknowns(model: &mut ModelInfo) -> impl Iterator<Item = &mut Unknown> {
    model.outputs.iter_mut().chain(model.initial_unknowns.iter_mut())
}

/// Takes every unknown's dependencies out of `model` into little-endian `u32`s: for each
/// unknown, 0 for none given (depends on all knowns), else 1 + their count, then the indices.
/// `None` when a count or an index does not fit a `u32`.
fn pack_dependencies(model: &mut ModelInfo) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    let mut put = |n: usize| u32::try_from(n).map(|n| out.extend_from_slice(&n.to_le_bytes()));
    for u in unknowns(model) {
        match u.dependencies.take() {
            None => put(0).ok()?,
            Some(deps) => {
                put(deps.len() + 1).ok()?;
                deps.into_iter().try_for_each(&mut put).ok()?;
            }
        }
    }
    Some(out)
}

/// Puts back what [`pack_dependencies`] took; `None` (a damaged file) unless `tail` holds
/// exactly the unknowns' lists.
fn unpack_dependencies(model: &mut ModelInfo, mut tail: &[u8]) -> Option<()> {
    let word = |w: &[u8]| u32::from_le_bytes([w[0], w[1], w[2], w[3]]) as usize;
    for u in unknowns(model) {
        let (n, rest) = tail.split_at_checked(4)?;
        let n = word(n);
        if n > 0 {
            let (deps, rest) = rest.split_at_checked((n - 1).checked_mul(4)?)?;
            u.dependencies = Some(deps.chunks_exact(4).map(word).collect());
            tail = rest;
        } else {
            tail = rest;
        }
    }
    tail.is_empty().then_some(())
}

/// Writes `kept` to `path` through a private name and a rename; a failure leaves no file.
fn keep(path: &Path, mut kept: Kept) {
    let Some(tail) = pack_dependencies(&mut kept.model) else { return };
    let Ok(mut bytes) = postcard::to_stdvec(&kept) else { return };
    bytes.extend_from_slice(&tail);
    static N: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let tmp = path.with_extension(format!("tmp-{}-{n}", std::process::id()));
    if std::fs::write(&tmp, bytes).is_err() || std::fs::rename(&tmp, path).is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cached_dir(dir: &Path) -> Unpacked {
        std::fs::write(dir.join(".lock"), "").unwrap();
        let lock = std::fs::File::open(dir.join(".lock")).unwrap();
        Unpacked::Cached { dir: dir.to_path_buf(), _lock: lock }
    }

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn a_cached_fmu_parses_once_and_reads_the_same_model_back() {
        let d = tempfile::tempdir().unwrap();
        let u = cached_dir(d.path());
        let first = model_info(&u, XML, "m.fmu").unwrap();
        assert!(d.path().join(FILE).is_file());
        assert_eq!(
            read(&d.path().join(FILE), XxHash3_128::oneshot(XML.as_bytes())),
            Some(first.clone())
        );
        assert_eq!(model_info(&u, XML, "m.fmu").unwrap(), first);
    }

    #[test]
    fn a_changed_document_or_a_damaged_file_is_parsed_again() {
        let d = tempfile::tempdir().unwrap();
        let u = cached_dir(d.path());
        model_info(&u, XML, "m.fmu").unwrap();
        let other = XML.replace("name=\"x\"", "name=\"y\"");
        assert_eq!(model_info(&u, &other, "m.fmu").unwrap().variables[0].name, "y");
        std::fs::write(d.path().join(FILE), b"not postcard").unwrap();
        assert_eq!(model_info(&u, XML, "m.fmu").unwrap().variables[0].name, "x");
        // The bad file was replaced by a good one.
        assert!(read(&d.path().join(FILE), XxHash3_128::oneshot(XML.as_bytes())).is_some());
    }

    #[test]
    fn dependencies_read_back_as_written_and_a_cut_tail_is_parsed_again() {
        let xml = XML
            .replace(
                "</ModelVariables>",
                r#"<ScalarVariable name="u" valueReference="1" causality="input"><Real start="0"/></ScalarVariable>
  <ScalarVariable name="z" valueReference="2" causality="output"><Real/></ScalarVariable>
  </ModelVariables>"#,
            )
            .replace(
                r#"<Unknown index="1"/></Outputs>"#,
                r#"<Unknown index="1" dependencies="2"/><Unknown index="3" dependencies=""/></Outputs>
    <InitialUnknowns><Unknown index="1"/></InitialUnknowns>"#,
            );
        let d = tempfile::tempdir().unwrap();
        let u = cached_dir(d.path());
        let parsed = model_info(&u, &xml, "m.fmu").unwrap();
        let deps: Vec<_> = parsed.outputs.iter().map(|o| o.dependencies.clone()).collect();
        assert_eq!(deps, [Some(vec![1]), Some(vec![])]);
        assert_eq!(parsed.initial_unknowns[0].dependencies, None);
        let digest = XxHash3_128::oneshot(xml.as_bytes());
        assert_eq!(read(&d.path().join(FILE), digest), Some(parsed.clone()));
        // A file cut inside its dependency lists is not read back: parsed (and kept) again.
        let bytes = std::fs::read(d.path().join(FILE)).unwrap();
        std::fs::write(d.path().join(FILE), &bytes[..bytes.len() - 4]).unwrap();
        assert_eq!(read(&d.path().join(FILE), digest), None);
        assert_eq!(model_info(&u, &xml, "m.fmu").unwrap(), parsed);
        assert_eq!(std::fs::read(d.path().join(FILE)).unwrap(), bytes);
    }

    #[test]
    fn without_the_cache_nothing_is_written() {
        let d = tempfile::tempdir().unwrap();
        let u = Unpacked::Temp(tempfile::tempdir_in(d.path()).unwrap());
        model_info(&u, XML, "m.fmu").unwrap();
        assert!(!u.path().join(FILE).exists());
    }
}
