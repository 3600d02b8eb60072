//! The sine-and-cosine kernel of the generated C and Rust (`export::sincos`) against the platform's libm
//! (glibc's `sin`/`cos`, which Rust's `f64::sin`/`f64::cos` also call on Linux): at most 4 ulp over a dense
//! sweep of the joint range and beyond, the neighbours of multiples of pi/4 (quadrant boundaries and zeros),
//! 0 and -0, large angles up to the kernel's bound (2^16 pi/2) and above it (the libm fallback), subnormals,
//! inf and NaN (NaN, like libm). The compilers are the real ones (gcc -O2, rustc -O); the measured maximum is
//! printed.
#![cfg(not(target_family = "wasm"))]

mod common;

use std::f64::consts::FRAC_PI_4;
use std::path::{Path, PathBuf};
use std::process::Command;
use symdyn::export::sincos;
use symdyn::rules::rng::SplitMix;

fn out_dir(what: &str) -> PathBuf {
    common::out_dir("trig-kernel", what)
}

use common::run;

fn neighbours(x: f64, k: u64, v: &mut Vec<f64>) {
    let b = x.to_bits();
    for d in 0..=k {
        v.push(f64::from_bits(b + d));
        if d > 0 && b >= d {
            v.push(f64::from_bits(b - d));
        }
    }
}

/// The angles checked, written as little-endian f64 for both drivers.
fn sweep() -> Vec<f64> {
    let mut v = Vec::new();
    // dense over the joint range and beyond: [-7, 7] in steps of 2^-17
    let step = 2f64.powi(-17);
    let n = (7.0 / step) as i64;
    v.extend((-n..=n).map(|i| i as f64 * step));
    // around multiples of pi/4: the quadrant boundaries (odd k) and the zeros of sin or cos (even k)
    for k in -2000i64..=2000 {
        for x in [
            k as f64 * FRAC_PI_4,
            (k as f64 * FRAC_PI_4).next_up_or_same(),
        ] {
            neighbours(x, 12, &mut v);
            neighbours(-x, 2, &mut v);
        }
    }
    let mut rng = SplitMix(0x5EED);
    let bound = 65536.0 * std::f64::consts::FRAC_PI_2;
    for _ in 0..40_000 {
        let k = (rng.unit() * 131_072.0).floor();
        neighbours(k * FRAC_PI_4, 3, &mut v);
    }
    // magnitudes from 1e-300 to past the bound, log-uniform, both signs
    for _ in 0..1_500_000 {
        let m = 10f64.powf(-300.0 + rng.unit() * 305.1);
        v.push(if rng.next_u64() & 1 == 0 { m } else { -m });
    }
    // uniform up to the bound and above it (the fallback)
    for _ in 0..500_000 {
        v.push((rng.unit() * 2.0 - 1.0) * bound);
        v.push((rng.unit() * 2.0 - 1.0) * 1e7);
    }
    neighbours(bound, 64, &mut v);
    neighbours(-bound, 64, &mut v);
    neighbours(1e5, 8, &mut v);
    v.extend([
        0.0,
        -0.0,
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        1e-310,
        1e22,
        -1e22,
        1e300,
        f64::MAX,
        f64::MIN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
    ]);
    while v.len() % 8 != 0 {
        v.push(0.5);
    }
    v
}

trait NextUp {
    fn next_up_or_same(self) -> f64;
}
impl NextUp for f64 {
    fn next_up_or_same(self) -> f64 {
        if self.is_finite() && self > 0.0 {
            f64::from_bits(self.to_bits() + 1)
        } else {
            self
        }
    }
}

fn write_sweep(dir: &Path) -> (PathBuf, usize) {
    let v = sweep();
    let mut bytes = Vec::with_capacity(8 * v.len());
    for x in &v {
        bytes.extend_from_slice(&x.to_le_bytes());
    }
    let p = dir.join("angles.bin");
    std::fs::write(&p, bytes).unwrap();
    (p, v.len())
}

/// `max_sin_ulp max_cos_ulp mismatches count` from a driver's output, with the bound asserted.
fn check(lang: &str, out: &str, count: usize) {
    let f: Vec<&str> = out.split_whitespace().collect();
    assert_eq!(f.len(), 6, "{lang} driver output: {out}");
    let (ms, mc): (f64, f64) = (f[0].parse().unwrap(), f[1].parse().unwrap());
    let (mismatch, n): (usize, usize) = (f[2].parse().unwrap(), f[3].parse().unwrap());
    eprintln!(
        "{lang} kernel vs libm over {n} angles: max error sin {ms:.3} ulp (at {}), cos {mc:.3} ulp (at {}); {mismatch} NaN/zero-sign mismatches",
        f[4], f[5]
    );
    assert_eq!(n, count, "{lang}: angles checked");
    assert_eq!(
        mismatch, 0,
        "{lang}: NaN or signed-zero results unlike libm"
    );
    assert!(ms <= 4.0 && mc <= 4.0, "{lang}: more than 4 ulp from libm");
}

const C_DRIVER: &str = r#"
#include <stdio.h>
#include <stdlib.h>
static double ulp_err(double a, double ref, long *mismatch)
{
    if (isnan(ref) || isnan(a)) {
        if (!(isnan(ref) && isnan(a))) ++*mismatch;
        return 0.0;
    }
    if (ref == 0.0) {
        if (a != 0.0 || signbit(a) != signbit(ref)) ++*mismatch;
        return 0.0;
    }
    return fabs(a - ref) / (nextafter(fabs(ref), INFINITY) - fabs(ref));
}
int main(int argc, char **argv)
{
    FILE *f = fopen(argv[1], "rb");
    double x[8], s[8], c[8], ms = 0, mc = 0, ws = 0, wc = 0;
    long n = 0, mismatch = 0;
    int i;
    (void)argc;
    if (!f) return 1;
    while (fread(x, sizeof(double), 8, f) == 8) {
        k_trig(8, x, s, c);
        for (i = 0; i < 8; i++) {
            double es = ulp_err(s[i], sin(x[i]), &mismatch), ec = ulp_err(c[i], cos(x[i]), &mismatch);
            if (es > ms) { ms = es; ws = x[i]; }
            if (ec > mc) { mc = ec; wc = x[i]; }
        }
        n += 8;
    }
    printf("%.6f %.6f %ld %ld %.17g %.17g\n", ms, mc, mismatch, n, ws, wc);
    return 0;
}
"#;

#[test]
fn c_trig_kernel_matches_libm() {
    if !common::have_tool("gcc") {
        return;
    }
    let d = out_dir("c");
    let (angles, count) = write_sweep(&d);
    let src = format!(
        "#include <math.h>\n#include <stdint.h>\n#include <string.h>\n{}{C_DRIVER}",
        sincos::c_kernel("k", 8)
    );
    std::fs::write(d.join("kernel.c"), src).unwrap();
    run(
        Command::new("gcc")
            .current_dir(&d)
            .args([
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-O2",
            ])
            .args(["kernel.c", "-o", "kernel", "-lm"]),
        "gcc kernel",
    );
    let out = run(Command::new(d.join("kernel")).arg(&angles), "C kernel");
    check("C", &out, count);
}

const RUST_DRIVER: &str = r#"
fn ulp_err(a: f64, r: f64, mismatch: &mut u64) -> f64 {
    if r.is_nan() || a.is_nan() {
        if !(r.is_nan() && a.is_nan()) {
            *mismatch += 1;
        }
        return 0.0;
    }
    if r == 0.0 {
        if a != 0.0 || a.is_sign_negative() != r.is_sign_negative() {
            *mismatch += 1;
        }
        return 0.0;
    }
    (a - r).abs() / (f64::from_bits(r.abs().to_bits() + 1) - r.abs())
}
fn main() {
    let path = std::env::args().nth(1).expect("angles file");
    let bytes = std::fs::read(path).expect("read angles");
    let (mut ms, mut mc, mut ws, mut wc, mut mismatch, mut n) = (0.0, 0.0, 0.0, 0.0, 0u64, 0u64);
    for chunk in bytes.chunks_exact(64) {
        let mut x = [0.0f64; 8];
        for i in 0..8 {
            x[i] = f64::from_le_bytes(chunk[8 * i..8 * i + 8].try_into().unwrap());
        }
        let (s, c) = trig(&x);
        for i in 0..8 {
            let es = ulp_err(s[i], x[i].sin(), &mut mismatch);
            let ec = ulp_err(c[i], x[i].cos(), &mut mismatch);
            if es > ms {
                ms = es;
                ws = x[i];
            }
            if ec > mc {
                mc = ec;
                wc = x[i];
            }
        }
        n += 8;
    }
    println!("{ms:.6} {mc:.6} {mismatch} {n} {ws:?} {wc:?}");
}
"#;

#[test]
fn rust_trig_kernel_matches_libm() {
    if !common::have_tool("rustc") {
        return;
    }
    let d = out_dir("rust");
    let (angles, count) = write_sweep(&d);
    let src = format!(
        "#![allow(clippy::all)]\n{}{RUST_DRIVER}",
        sincos::rust_kernel()
    );
    std::fs::write(d.join("kernel.rs"), src).unwrap();
    run(
        Command::new("rustc")
            .current_dir(&d)
            .args(["--edition", "2021", "-O", "-D", "warnings"])
            .args(["kernel.rs", "-o", "kernel"]),
        "rustc kernel",
    );
    let out = run(Command::new(d.join("kernel")).arg(&angles), "Rust kernel");
    check("Rust", &out, count);
}
