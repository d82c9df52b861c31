//! Prints one muscle's path length, lengthening speed and non-zero moment arms at a pose:
//! `cargo run -p exo-osim --example path_geometry -- MODEL.osim MUSCLE [POSE_FILE]`, where
//! the pose file has lines `coordinate value [speed]` (absent coordinates at their defaults,
//! coupled ones following their independent coordinates).

use std::path::Path;

use exo_osim::{Kinematics, MuscleOptions, PathWorkspace};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        return Err("usage: path_geometry MODEL.osim MUSCLE [POSE_FILE]".into());
    }
    let (model, muscles) = exo_osim::load_with_muscles(
        Path::new(&args[1]),
        Kinematics::OpenSim,
        MuscleOptions::default(),
    )?;
    let m = muscles.index(&args[2]).ok_or_else(|| format!("no muscle {:?}", args[2]))?;
    let tree = &model.tree;
    let mut q = tree.default_q();
    let mut qd = vec![0.0; tree.nq()];
    if let Some(file) = args.get(3) {
        for (n, line) in std::fs::read_to_string(file)?.lines().enumerate() {
            let words: Vec<&str> = line.split_whitespace().collect();
            let Some(name) = words.first() else { continue };
            let c = tree
                .coordinate_index(name)
                .ok_or_else(|| format!("{file}:{}: no coordinate {name:?}", n + 1))?;
            q[c] = words.get(1).ok_or_else(|| format!("{file}:{}: no value", n + 1))?.parse()?;
            qd[c] = words.get(2).map_or(Ok(0.0), |s| s.parse())?;
        }
    }
    let mut qdd = vec![0.0; tree.nq()];
    model.apply_couplers(&mut q, &mut qd, &mut qdd);
    let mut ws = PathWorkspace::default();
    muscles.compute(&model, &q, &qd, &mut ws)?;
    println!(
        "{}: length {:.15} m, lengthening speed {:.15} m/s",
        args[2], ws.length[m], ws.speed[m]
    );
    for (c, r) in ws.moment_arms_of(m, tree.nq()).iter().enumerate().filter(|(_, r)| **r != 0.0) {
        println!("  moment arm about {}: {r:.15} m", tree.coordinates()[c].name);
    }
    Ok(())
}
