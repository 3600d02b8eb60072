//! Golden files: tests/golden/<robot>/<target>.<ext> for LaTeX and code, compared exactly; regenerated when
//! SYMDYN_BLESS=1. The numbers they compute are checked by tests/export_code.rs (same robots, same code).
#![cfg(not(target_family = "wasm"))]

use std::path::Path;
use symdyn::{export, generate, reduce, ExportOptions, Options, ReduceOptions, Target};

fn golden(robot: &str, urdf: &str, targets: &[Target]) {
    let m = reduce(
        &generate(urdf, &Options::default()).unwrap(),
        &ReduceOptions::default(),
    )
    .unwrap();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(robot);
    let bless = std::env::var("SYMDYN_BLESS").is_ok_and(|v| v == "1");
    let mut stale = Vec::new();
    for &t in targets {
        let text = export(&m, t, &ExportOptions::default()).unwrap();
        let name = format!("{}.{}", format!("{t:?}").to_lowercase(), t.extension());
        let path = dir.join(&name);
        if bless {
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(&path, &text).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&path)
            .unwrap_or_else(|_| panic!("missing {}: run with SYMDYN_BLESS=1", path.display()));
        if want != text {
            let line = want
                .lines()
                .zip(text.lines())
                .position(|(a, b)| a != b)
                .unwrap_or(want.lines().count().min(text.lines().count()));
            stale.push(format!(
                "{robot}/{name} (first difference at line {})",
                line + 1
            ));
        }
    }
    assert!(
        stale.is_empty(),
        "golden files differ (review, then regenerate with SYMDYN_BLESS=1): {stale:?}"
    );
}

#[test]
fn planar2r_golden() {
    golden(
        "planar2r",
        include_str!("../robots/planar2r.urdf"),
        &[
            Target::Latex,
            Target::C,
            Target::CHeader,
            Target::Python,
            Target::Matlab,
        ],
    );
}

#[test]
fn puma560_golden() {
    golden(
        "puma560",
        include_str!("../robots/puma560.urdf"),
        &[Target::Latex, Target::C, Target::CHeader],
    );
}
