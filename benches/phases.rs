//! Phase timings: phase 1 (URDF -> Newton-Euler graph), phase 2 (graph -> fully developed expressions), and
//! generate + reduce (phases 1-4), on the PUMA 560 (numeric and symbolic), the UR5 and Solo-12.
//!
//! Run: `flock /tmp/symdyn-cargo.lock cargo bench --bench phases` (sample size 10, 1 s measurement each).
//!
//! History (criterion's median estimate; 2-core machine shared with other builds, so +-30 %; release, LTO):
//!
//! | date       | commit   | benchmark                        | time      |
//! |------------|----------|----------------------------------|-----------|
//! | 2026-12-13 | 6034ec3+ | phase1/puma560 numeric           | 2.99 ms   |
//! | 2026-12-13 | 6034ec3+ | phase1/puma560 symbolic          | 2.78 ms   |
//! | 2026-12-13 | 6034ec3+ | phase1/ur5 numeric               | 4.21 ms   |
//! | 2026-12-13 | 6034ec3+ | phase1/solo12 numeric            | 11.8 ms   |
//! | 2026-12-13 | 6034ec3+ | phase2/puma560 numeric           | 21.7 ms   |
//! | 2026-12-13 | 6034ec3+ | phase2/puma560 symbolic          | 201 ms    |
//! | 2026-12-13 | 6034ec3+ | phase2/ur5 numeric               | 21.3 ms   |
//! | 2026-12-13 | 6034ec3+ | generate+reduce/puma560 numeric  | 84.5 ms   |
//! | 2026-12-13 | 6034ec3+ | generate+reduce/puma560 symbolic | 697 ms    |
//! | 2026-12-14 | e036fd6  | phase1/puma560 numeric (quiet)   | 1.08 ms   |
//! | 2026-12-14 | e036fd6  | phase1/puma560 symbolic          | 1.02 ms   |
//! | 2026-12-14 | e036fd6  | phase1/ur5 numeric               | 1.35 ms   |
//! | 2026-12-14 | e036fd6  | phase1/solo12 numeric            | 3.27 ms   |
//! | 2026-12-14 | e036fd6  | phase2/puma560 numeric           | 9.15 ms   |
//! | 2026-12-14 | e036fd6  | phase2/puma560 symbolic          | 47.2 ms   |
//! | 2026-12-14 | e036fd6  | phase2/ur5 numeric               | 7.97 ms   |
//! | 2026-12-14 | e036fd6  | generate+reduce/puma560 numeric  | 60.6 ms   |
//! | 2026-12-14 | e036fd6  | generate+reduce/puma560 symbolic | 293 ms    |

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use std::hint::black_box;
use std::time::Duration;
use symdyn::{generate, generate_graph, reduce, Options, ReduceOptions};

const PUMA: &str = include_str!("../robots/puma560.urdf");
const UR5: &str = include_str!("../tests/data/reference/urdf/ur5.urdf");
const SOLO: &str = include_str!("../tests/data/reference/urdf/solo12.urdf");

fn opts(symbolic: bool) -> Options {
    Options {
        symbolic,
        ..Options::default()
    }
}

fn phase1(c: &mut Criterion) {
    let mut g = c.benchmark_group("phase1");
    g.sample_size(20).measurement_time(Duration::from_secs(1));
    for (name, urdf, symbolic) in [
        ("puma560 numeric", PUMA, false),
        ("puma560 symbolic", PUMA, true),
        ("ur5 numeric", UR5, false),
        ("solo12 numeric", SOLO, false),
    ] {
        let o = opts(symbolic);
        g.bench_function(name, |b| {
            b.iter(|| generate_graph(black_box(urdf), &o).expect("phase 1"))
        });
    }
    g.finish();
}

fn phase2(c: &mut Criterion) {
    let mut g = c.benchmark_group("phase2");
    g.sample_size(10).measurement_time(Duration::from_secs(1));
    for (name, urdf, symbolic) in [
        ("puma560 numeric", PUMA, false),
        ("puma560 symbolic", PUMA, true),
        ("ur5 numeric", UR5, false),
    ] {
        let graph = generate_graph(urdf, &opts(symbolic)).expect("phase 1");
        g.bench_function(name, |b| {
            b.iter_batched(
                || graph.clone(),
                |mut m| {
                    m.develop().expect("phase 2");
                    m
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

fn generate_reduce(c: &mut Criterion) {
    let mut g = c.benchmark_group("generate+reduce");
    g.sample_size(10).measurement_time(Duration::from_secs(2));
    let ro = ReduceOptions::default();
    for (name, symbolic) in [("puma560 numeric", false), ("puma560 symbolic", true)] {
        let o = opts(symbolic);
        g.bench_function(name, |b| {
            b.iter(|| {
                let m = generate(black_box(PUMA), &o).expect("generates");
                reduce(&m, &ro).expect("reduces")
            })
        });
    }
    g.finish();
}

criterion_group!(benches, phase1, phase2, generate_reduce);
criterion_main!(benches);
