//! Where the operations of a robot's Newton-Euler recursion go, stage by stage (a measurement aid for
//! `scripts/bench.sh`'s figures): `cargo run --release --example ops_by_stage -- puma560 [--symbolic]`.
//!
//! For each framing that competes (`recursive::framed`) and each formulation (direct or U matrix; the moment
//! classic, linear or chosen per body) it prints the mul/add added by each stage of the graph: angular velocity
//! and acceleration (w, w'), linear acceleration (v'), the bodies' forces F and moments N, the backward
//! recursion (f, n), and the projection on the joint axis (P). A stage's figure is what computing it adds to the
//! stages above it. `--opt`: after `graph_opt` (names follow the rebuilt nodes); `--no-gravity`: the recursion
//! without gravity; `--h`: at q'' = 0 (the output h); `--base-params`: in the model's base parameters.

use symdyn::expr::Symbols;
use symdyn::graph::NodeId;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map(String::as_str).unwrap_or("puma560");
    let symbolic = args.iter().any(|a| a == "--symbolic");
    let gravity = !args.iter().any(|a| a == "--no-gravity");
    let optimised = args.iter().any(|a| a == "--opt");
    // --h: the recursion at q'' = 0 (the output h = n + h_G)
    let no_ddq = args.iter().any(|a| a == "--h");
    let text = match symdyn::robot::bundled::robot(name) {
        Some(t) => t.to_string(),
        None => std::fs::read_to_string(name).unwrap_or_else(|e| panic!("{name}: {e}")),
    };
    let options = symdyn::Options {
        symbolic,
        base_params: args.iter().any(|a| a == "--base-params"),
        ..Default::default()
    };
    // the base-parameter substitution, if asked for, from the model symdyn builds
    let base = symdyn::generate(&text, &options).expect("model").base;
    let robot = symdyn::robot::urdf::robot_from_urdf_snapped(
        &text,
        options.gravity,
        options.mimic,
        options.snap_angles,
        options.floating_base,
    )
    .expect("robot");
    let (main, alts) = symdyn::recursion::recursive::framed(
        robot,
        options.frames,
        options.symbolic,
        options.internal_parameters,
    );
    let stages: [(&str, &[&str]); 6] = [
        ("w, w'", &["w", "wd"]),
        ("v'", &["vd"]),
        ("F", &["F"]),
        ("N", &["N"]),
        ("f, n", &["f", "n"]),
        ("P", &["P"]),
    ];
    for (fi, r) in std::iter::once(&main).chain(alts.iter()).enumerate() {
        for form in symdyn::recursion::newton_euler::Formulation::every() {
            let mut s = Symbols::default();
            let ne = symdyn::recursion::newton_euler::build_variant(
                r,
                symbolic,
                gravity,
                form,
                &|v| no_ddq && matches!(v, symdyn::expr::Var::Ddq(_)),
                base.as_deref(),
                &mut s,
            );
            let (opt, tau) = if optimised {
                symdyn::graph::opt::optimise(ne.graph.clone(), ne.tau.clone(), &s)
            } else {
                (ne.graph.clone(), ne.tau.clone())
            };
            let g = &opt;
            // only what the joint forces need (a named node may be computed for nothing, e.g. f1)
            let needed = g.reachable(&tau);
            let mut acc: Vec<NodeId> = Vec::new();
            let mut prev = (0, 0);
            let mut line = format!(
                "framing {fi} {:<15}",
                format!("{}{:?}", if form.u_form { "U " } else { "" }, form.moment)
            );
            for (label, prefixes) in stages {
                for (&id, n) in &g.names {
                    let stem = n.trim_end_matches(['x', 'y', 'z']);
                    let stem = stem.trim_end_matches(|c: char| c.is_ascii_digit());
                    if prefixes.contains(&stem) && needed[id as usize] {
                        acc.push(id);
                    }
                }
                if label == "P" {
                    acc.extend(&tau);
                }
                let c = g.counts(&acc, &s);
                line += &format!(" | {label} {}/{}", c.mul - prev.0, c.add - prev.1);
                prev = (c.mul, c.add);
            }
            line += &format!(" | total {}/{}", prev.0, prev.1);
            println!("{line}");
        }
    }
}
