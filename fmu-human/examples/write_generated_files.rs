//! Rewrites the generated files that fmu-human commits: the built-in model at the default body
//! mass and height (`resources/builtin_75kg_175cm.osim`, shipped in the FMU) and
//! `modelDescription.xml`. Tests fail when either is stale.

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let osim = fmu_human::builtin::osim_text(75.0, 1.75).expect("default parameters are valid");
    let xml = fmi2_export::xml::model_description_xml(fmu_human::variables::spec());
    for (path, text) in [
        (dir.join("resources/builtin_75kg_175cm.osim"), osim),
        (dir.join("modelDescription.xml"), xml),
    ] {
        std::fs::write(&path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        println!("wrote {}", path.display());
    }
}
