//! Identification from a recording (run by scripts/bench_identify.sh): per recording CSV the time to read it,
//! to build the base regressor (`identify::identify`) and to estimate (Y_b at every sample, the ordinary and
//! the weighted fit, the covariance), median of N runs; and per robot the condition number of `excite`'s
//! trajectory against random Fourier trajectories within the same bounds (the same harmonics, period and
//! number of samples).
//!
//!   cargo run --release --example bench_identify N URDF:CSV [URDF:CSV...] -- URDF [URDF...]

use std::time::Instant;
use symdyn::identify::estimate::{estimate, read_csv};
use symdyn::identify::excitation::{condition_number, optimise, random, Bounds, Settings};
use symdyn::identify::identify;
use symdyn::robot::JointTerms;
use symdyn::{generate_graph, Options};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(3);
    let split = args.iter().position(|a| a == "--").unwrap_or(args.len());
    let terms = JointTerms {
        armature: true,
        viscous: true,
        coulomb: true,
        offset: true,
    };
    let opts = Options {
        joint_terms: terms,
        ..Options::default()
    };
    println!("| recording | DOF | samples | base parameters | read CSV | build Y_b | estimate | total | condition number |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for spec in &args[1..split] {
        let (urdf_path, csv_path) = spec.split_once(':').expect("URDF:CSV");
        let urdf = std::fs::read_to_string(urdf_path).expect("reads the URDF");
        let text = std::fs::read_to_string(csv_path).expect("reads the CSV");
        let (mut t_read, mut t_id, mut t_est) = (Vec::new(), Vec::new(), Vec::new());
        let mut last = None;
        for _ in 0..n {
            let t0 = Instant::now();
            let model = generate_graph(&urdf, &opts).expect("generates");
            let rec = read_csv(&text, &model.dof_names(), csv_path, true).expect("reads");
            let t1 = Instant::now();
            let id = identify(&model).expect("identifies");
            let t2 = Instant::now();
            let e = estimate(&model, &id, &rec, None).expect("estimates");
            let t3 = Instant::now();
            t_read.push((t1 - t0).as_secs_f64());
            t_id.push((t2 - t1).as_secs_f64());
            t_est.push((t3 - t2).as_secs_f64());
            last = Some((model.dof(), rec.len(), e));
        }
        let (dof, samples, e) = last.expect("one run");
        let (r, i, s) = (median(t_read), median(t_id), median(t_est));
        let name = std::path::Path::new(csv_path)
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        println!(
            "| {name} | {dof} | {samples} | {} | {:.0} ms | {:.0} ms | {:.0} ms | {:.0} ms | {:.1} |",
            e.base_parameters.len(),
            r * 1e3,
            i * 1e3,
            s * 1e3,
            (r + i + s) * 1e3,
            e.condition_number
        );
    }
    if split >= args.len() {
        return;
    }
    println!();
    println!("| robot | harmonics | bounds | excite: condition number | random (5 seeds): median, best | search time |");
    println!("|---|---|---|---|---|---|");
    for urdf_path in &args[split + 1..] {
        let urdf = std::fs::read_to_string(urdf_path).expect("reads the URDF");
        let model = generate_graph(&urdf, &opts).expect("generates");
        let id = identify(&model).expect("identifies");
        let settings = Settings::new(5, 10.0);
        let bounds = Bounds::of(&model.robot, true);
        let t0 = Instant::now();
        let best = optimise(&model, &id, &settings, &bounds).expect("optimises");
        let secs = t0.elapsed().as_secs_f64();
        let fine = 1000;
        let ce = condition_number(&model, &id, &best, fine).expect("cond");
        let rs: Vec<f64> = (1..=5)
            .map(|s| {
                condition_number(
                    &model,
                    &id,
                    &random(&model, &settings, &bounds, 7000 + s),
                    fine,
                )
                .expect("cond")
            })
            .collect();
        let best_r = rs.iter().copied().fold(f64::INFINITY, f64::min);
        let name = std::path::Path::new(urdf_path)
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        println!(
            "| {name} | 5 | URDF limits | {ce:.1} | {:.1}, {best_r:.1} | {secs:.1} s ({} evaluations) |",
            median(rs),
            best.evaluations
        );
    }
}
