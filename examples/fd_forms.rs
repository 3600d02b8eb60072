//! The forward dynamics' forms side by side (a measurement aid for docs/benchmarks.md): the exported FD's
//! mul/add (the LTDL of H or the articulated-body recursion, whichever is cheaper), the LTDL's alone (what FD
//! was before the recursion competed), and the articulated-body recursion's own in each framing, with its
//! velocities and on tau - h, in the model's parameters and in base parameters (which export does not build).
//!
//!     cargo run --release --example fd_forms -- URDF... [--symbolic]

use symdyn::recursion::aba;
use symdyn::recursion::forms::Output;
use symdyn::{generate, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let symbolic = args.iter().any(|a| a == "--symbolic");
    for path in args.iter().filter(|a| !a.starts_with("--")) {
        let urdf = std::fs::read_to_string(path)?;
        let opts = Options {
            symbolic,
            ..Options::default()
        };
        let m = generate(&urdf, &opts)?;
        let p = symdyn::pipeline::prepare(&m, &[Output::FD], false)?.model;
        let mut s = p.symbols.clone();
        let fd = p
            .outputs
            .iter()
            .find(|c| c.output == Output::FD)
            .ok_or("no FD")?;
        let c = fd.graph.counts(&fd.nodes, &s);
        println!("{path}: FD {}/{} ({:?})", c.mul, c.add, fd.chosen);
        let ltdl = symdyn::recursion::motion::forward_dynamics_code(
            &p.outputs,
            p.closure.as_ref(),
            None,
            None,
            &mut s,
        )
        .ok_or("no H or h")?;
        let c = ltdl.graph.counts(&ltdl.nodes, &s);
        println!("  LTDL alone {}/{} ({:?})", c.mul, c.add, ltdl.chosen);
        let nle = p
            .outputs
            .iter()
            .find(|c| c.output == Output::Nle)
            .ok_or("no h")?;
        let sub = symdyn::identify::base_substitution(&p).ok().map(|x| x.0);
        for (f, r) in p.framings().enumerate() {
            for (what, base) in [("model's", p.base.as_deref()), ("base", sub.as_ref())] {
                if what == "base" && base.is_none() {
                    continue;
                }
                for (how, h) in [
                    ("alone", None),
                    ("on h", Some((&nle.graph, &nle.nodes[..]))),
                ] {
                    if let Some((g, out)) = aba::build(r, symbolic, base, h, &mut s) {
                        let c = g.counts(&out, &s);
                        println!(
                            "  ABA framing {f} {what} parameters {how}: {}/{}",
                            c.mul, c.add
                        );
                    }
                }
            }
        }
    }
    Ok(())
}
