use symdyn::expr::Var;
use symdyn::reduce::factor::Factorer;
use symdyn::{generate_developed, reduce, ExprKind, Options};
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let kind = match std::env::args().nth(2).as_deref() {
        Some("H") => ExprKind::H,
        Some("P") => ExprKind::P,
        _ => ExprKind::HG,
    };
    let urdf = std::fs::read_to_string(&path).unwrap();
    let m = reduce(
        &generate_developed(&urdf, &Options::default()).unwrap(),
        &Default::default(),
    )
    .unwrap();
    let polys: Vec<_> = m.expressions_of(kind).map(|e| e.best().clone()).collect();
    let n = m.dof();
    for (i, p) in polys.iter().enumerate() {
        println!("{i}: {}", show(&m, p));
    }
    for mode in 0..18 {
        let (vm, tm, vel_above) = (mode % 3, (mode / 3) % 3, mode / 9 == 0);
        let mut f = Factorer::new(&m.symbols, &m.limits());
        {
            let pr = (0..m.symbols.len() as u32)
                .map(|v| {
                    let j = match m.symbols.var(v) {
                        Var::Sin(a) | Var::Cos(a) => m
                            .symbols
                            .angle(*a)
                            .terms
                            .iter()
                            .map(|t| t.0 as usize)
                            .min()
                            .unwrap_or(0),
                        Var::Q(i) | Var::Dq(i) | Var::Ddq(i) => *i as usize,
                        Var::Param(_) => return 0,
                    };
                    let trig = matches!(m.symbols.var(v), Var::Sin(_) | Var::Cos(_));
                    let md = if trig { tm } else { vm };
                    let within = match md {
                        0 => 1,
                        1 => 1 + n - j,
                        _ => 2 + j,
                    };
                    let tier = if trig != vel_above { n + 3 } else { 0 };
                    tier + within
                })
                .collect();
            f.priority = Some(pr);
        }
        let nodes: Vec<_> = polys.iter().map(|p| f.build(p)).collect();
        let c0 = f.graph.counts(&nodes, &m.symbols);
        let (g, nn) = symdyn::graph_opt::optimise(f.graph, nodes, &m.symbols);
        let c1 = g.counts(&nn, &m.symbols);
        println!(
            "mode {mode} vel {vm} trig {tm} vel_above {vel_above}: raw {}/{} opt {}/{}",
            c0.mul, c0.add, c1.mul, c1.add
        );
    }
}
#[allow(dead_code)]
pub fn show(m: &symdyn::Model, p: &symdyn::expr::Poly) -> String {
    let mut s = String::new();
    for (mo, k) in &p.terms {
        s += &format!(" {k:+.4}");
        for (v, d) in mo.factors() {
            let name = match m.symbols.var(v) {
                Var::Sin(a) => format!(
                    "s{:?}",
                    m.symbols
                        .angle(*a)
                        .terms
                        .iter()
                        .map(|t| t.0 + 1)
                        .collect::<Vec<_>>()
                ),
                Var::Cos(a) => format!(
                    "c{:?}",
                    m.symbols
                        .angle(*a)
                        .terms
                        .iter()
                        .map(|t| t.0 + 1)
                        .collect::<Vec<_>>()
                ),
                x => format!("{x:?}"),
            };
            s += &format!(
                "*{name}{}",
                if d > 1 {
                    format!("^{d}")
                } else {
                    String::new()
                }
            );
        }
    }
    s
}
