//! What the master's in-process tests share: the two-mass oscillator system with its FMUs.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use tribodyn::fmi2::package::package;
use tribodyn::master::system::System;

/// The oscillator system with its FMUs packaged from this build's cdylibs (found there by name:
/// the test needs no earlier scripts/build-fmus).
pub fn system() -> System {
    static FMUS: OnceLock<PathBuf> = OnceLock::new();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let fmus = FMUS.get_or_init(|| {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = std::process::Command::new(cargo)
            .args(["build", "--quiet", "-p", "oscillator_a", "-p", "oscillator_b", "--lib"])
            .current_dir(root)
            .status()
            .expect("cargo runs");
        assert!(status.success(), "building the oscillator cdylibs failed");
        let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
        let out = target.join("master-oscillator-fmus");
        std::fs::create_dir_all(&out).unwrap();
        for c in ["oscillator_a", "oscillator_b"] {
            package(&target.join(format!("debug/lib{c}.so")), None, None, &out).unwrap();
        }
        out
    });
    let ssd = root.join("fmu/systems/oscillator/oscillator.ssd");
    let xml = std::fs::read_to_string(&ssd).unwrap();
    // Resolved against the packaged directory: the SSD's relative FMU names are found there.
    let system = System::parse_ssd(&xml, fmus, &[fmus.clone()]).unwrap();
    assert!(system.components.iter().all(|c| c.source.starts_with(fmus)));
    system
}

