//! Identification figures (run by scripts/bench_ident.sh): per robot and per grouping (the closed-form rules,
//! the rank alone) the number of base parameters and how many the rules alone define, the time to compute
//! them (`identification::identify`: the regressor graphs, 200 stacked states, rules and rank, Y and Y_b in
//! each framing, the exactness check; median of N runs after one warm-up), the operation counts of the
//! regressor Y and the base regressor Y_b, and of P in standard and in base parameters (symbolic and
//! numeric), mul/add.
//!
//!   cargo run --release --example bench_ident [N] [URDF...]     (BENCH_GROUPING=rules|rank: that one only)

use std::time::Instant;
use symdyn::identify::{identify, Source};
use symdyn::model::Grouping;
use symdyn::recursion::forms::Output;
use symdyn::{generate, Model, Options};

fn p_counts(urdf: &str, symbolic: bool, base_params: bool, grouping: Grouping) -> String {
    let m = generate(
        urdf,
        &Options {
            symbolic,
            base_params,
            grouping,
            ..Options::default()
        },
    )
    .expect("generates");
    let c = m.outputs.iter().find(|c| c.output == Output::P).expect("P");
    let k = c.graph.counts(&c.nodes, &m.symbols);
    format!("{}/{}", k.mul, k.add)
}

/// The groupings measured: both, or the one `BENCH_GROUPING` names (the rank alone takes minutes on a
/// 100-DOF tree).
fn groupings() -> Vec<Grouping> {
    match std::env::var("BENCH_GROUPING")
        .ok()
        .as_deref()
        .and_then(Grouping::parse)
    {
        Some(g) => vec![g],
        None => vec![Grouping::Rules, Grouping::Rank],
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let mut args = std::env::args().skip(1).peekable();
    let n: usize = match args.peek().and_then(|a| a.parse().ok()) {
        Some(n) => {
            args.next();
            n
        }
        None => 5,
    };
    let mut robots: Vec<(String, String)> = args
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"));
            (p, text)
        })
        .collect();
    if robots.is_empty() {
        robots.push((
            "puma560".into(),
            symdyn::robot::bundled::robot("puma560").unwrap().into(),
        ));
    }
    println!(
        "| robot | grouping | DOF | standard | base | from the rules | identify ms (median of {n}) | Y mul/add | Y_b mul/add | P standard sym | P base sym | P numeric (default) | P numeric base |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (name, urdf) in robots {
        for grouping in groupings() {
            let options = Options {
                grouping,
                ..Options::default()
            };
            let m: Model = generate(&urdf, &options).expect("generates");
            let mut times = Vec::new();
            let mut id = identify(&m).expect("identifies"); // warm-up
            for _ in 0..n {
                let t = Instant::now();
                id = identify(&m).expect("identifies");
                times.push(t.elapsed().as_secs_f64() * 1e3);
            }
            let y = id.regressor.recursive.unwrap_or_default();
            let yb = id.base_regressor.recursive.unwrap_or_default();
            let short = std::path::Path::new(&name)
                .file_stem()
                .map_or(name.clone(), |s| s.to_string_lossy().into_owned());
            let rules = id.base.iter().filter(|b| b.source == Source::Rules).count();
            println!(
                "| {short} | {grouping:?} | {} | {} | {} | {rules} | {:.1} | {}/{} | {}/{} | {} | {} | {} | {} |",
                m.dof(),
                id.params.len(),
                id.rank,
                median(times),
                y.mul,
                y.add,
                yb.mul,
                yb.add,
                p_counts(&urdf, true, false, grouping),
                p_counts(&urdf, true, true, grouping),
                p_counts(&urdf, false, false, grouping),
                p_counts(&urdf, false, true, grouping),
            );
        }
    }
}
