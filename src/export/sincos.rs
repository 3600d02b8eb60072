//! The sine-and-cosine kernel written into C and Rust code: the sines and cosines of all evaluated angles of
//! a function at once, cheaper than one libm call per function and as accurate (within 1 ulp of glibc's, the
//! test `trig_kernel_matches_libm` sweeps it).
//!
//! Per angle x: n = nearest integer to x 2/pi (adding and subtracting 1.5 2^52), one Cody–Waite reduction
//! y + yl = x - n pi/2 with pi/2 = P1 + P1T (P1 has 33 bits, so n P1 is exact for |n| < 2^20; fdlibm's
//! `__ieee754_rem_pio2` constants), then fdlibm's minimax kernels `__kernel_sin` and `__kernel_cos` on
//! [-pi/4, pi/4] (Sun Microsystems 1993; musl's `__sin.c`, `__cos.c`), both always, the quadrant n mod 4
//! choosing and signing them by bit operations: no branch in the loop, so gcc -O2 and LLVM vectorise it
//! (the lane count is even: SSE2 holds two doubles). A lane is recomputed by libm when |n| >= 2^16 (|x| >
//! 102943 rad), x is infinite or NaN, or the reduced angle is within 2^-16 of zero with n != 0, where the
//! 85 bits of P1 + P1T no longer leave a few ulp (lanes with that many joint turns, or within 2^-16 rad of a
//! multiple of pi/2, are rare). The rounding trick and the error terms need IEEE arithmetic: under
//! `-ffast-math` (`__FAST_MATH__`) the C kernel calls libm instead.

/// Reduction by pi/2: 2/pi, pi/2 = P1 + P1T (fdlibm `invpio2`, `pio2_1`, `pio2_1t`), 1.5 2^52.
const REDUCTION: [(&str, &str); 4] = [
    ("INVPIO2", "6.36619772367581382433e-01"),
    ("P1", "1.57079632673412561417e+00"),
    ("P1T", "6.07710050650619224932e-11"),
    ("TOINT", "6755399441055744.0"),
];
/// fdlibm `__kernel_sin` S1..S6 and `__kernel_cos` C1..C6.
const S: [&str; 6] = [
    "-1.66666666666666324348e-01",
    "8.33333333332248946124e-03",
    "-1.98412698298579493134e-04",
    "2.75573137070700676789e-06",
    "-2.50507602534068634195e-08",
    "1.58969099521155010221e-10",
];
const C: [&str; 6] = [
    "4.16666666666666019037e-02",
    "-1.38888888888741095749e-03",
    "2.48015872894767294178e-05",
    "-2.75573143513906633035e-07",
    "2.08757232129817482790e-09",
    "-1.13596475577881948265e-11",
];

fn k(name: &str) -> &'static str {
    REDUCTION.iter().find(|c| c.0 == name).expect("constant").1
}

/// Lanes the kernel is called with for `angles` evaluated angles: even, so the loop is whole vectors.
pub fn lanes(angles: usize) -> usize {
    angles + angles % 2
}

/// The C kernel `static void <prefix>_trig(int n, x, s, c)` for at most `max_lanes` lanes.
pub fn c_kernel(prefix: &str, max_lanes: usize) -> String {
    let lanes = max_lanes.to_string();
    fill(C_KERNEL, &[("prefix", prefix), ("max_lanes", &lanes)])
}

const C_KERNEL: &str = r#"
/* Sines and cosines of n angles at once (n even, at most {max_lanes}): one Cody-Waite reduction by pi/2 and
 * fdlibm's minimax kernels (__kernel_sin, __kernel_cos on [-pi/4, pi/4]; constants from fdlibm's
 * __ieee754_rem_pio2, k_sin.c, k_cos.c, Sun Microsystems 1993), the quadrant chosen by bit operations, so
 * the loop has no branch and gcc -O2 vectorises it. Within 1 ulp of libm; lanes with |x| > 102943 rad, inf,
 * not-a-number, or a reduced angle within 2^-16 of 0 (beyond pi/4) are recomputed by libm. */
static void {prefix}_trig(int n, const double *restrict x, double *restrict s, double *restrict c)
{{
    int i;
#ifdef __FAST_MATH__
    /* the rounding constant and the error terms need IEEE arithmetic */
    for (i = 0; i < n; i++) {{
        s[i] = sin(x[i]);
        c[i] = cos(x[i]);
    }}
#else
    uint64_t bad[{max_lanes}], any = 0;
    for (i = 0; i < n; i++) {{
        const double xi = x[i];
        const double t = xi * {invpio2} + {toint};
        const double fn = t - {toint};
        const double r = xi - fn * {p1};
        const double w = fn * {p1t};
        const double y = r - w;
        const double yl = (r - y) - w;
        const double z = y * y, zz = z * z, v = z * y;
        const double rs = {s2} + z * ({s3} + z * {s4}) + z * zz * ({s5} + z * {s6});
        const double sn = y - ((z * (0.5 * yl - v * rs) - yl) - v * ({s1}));
        const double rc = z * ({c1} + z * ({c2} + z * {c3})) + zz * zz * ({c4} + z * ({c5} + z * ({c6})));
        const double hz = 0.5 * z, w1 = 1.0 - hz;
        const double cn = w1 + (((1.0 - w1) - hz) + (z * rc - y * yl));
        uint64_t nb, yb, sb, cb, odd, d;
        memcpy(&nb, &t, 8);
        memcpy(&yb, &y, 8);
        memcpy(&sb, &sn, 8);
        memcpy(&cb, &cn, 8);
        /* n = the low bits of t; out of range: |n| >= 2^16 (or t not an integer: inf, not-a-number, huge x) */
        d = nb - 0x4338000000000000u;
        bad[i] = ((d + 0x10000u) >> 17) | ((((yb >> 52) & 0x7ffu) - 1007u) >> 63 & (d | (0u - d)) >> 63);
        odd = 0u - (nb & 1u);
        d = ((sb & ~odd) | (cb & odd)) ^ ((nb & 2u) << 62);
        cb = ((cb & ~odd) | (sb & odd)) ^ (((nb + 1u) & 2u) << 62);
        memcpy(&s[i], &d, 8);
        memcpy(&c[i], &cb, 8);
    }}
    for (i = 0; i < n; i++)
        any |= bad[i];
    if (any)
        for (i = 0; i < n; i++)
            if (bad[i]) {{
                s[i] = sin(x[i]);
                c[i] = cos(x[i]);
            }}
#endif
}}
"#;

/// The Rust kernel `fn trig<const N: usize>(x: &[f64; N]) -> ([f64; N], [f64; N])` (same algorithm; the
/// fallback is `f64::sin`/`f64::cos`).
pub fn rust_kernel() -> String {
    fill(RUST_KERNEL, &[])
}

const RUST_KERNEL: &str = r#"
/// Sines and cosines of N angles at once: one Cody-Waite reduction by pi/2 and fdlibm's minimax kernels
/// (__kernel_sin, __kernel_cos on [-pi/4, pi/4]; constants from fdlibm's __ieee754_rem_pio2, k_sin.c,
/// k_cos.c, Sun Microsystems 1993), the quadrant chosen by bit operations so the loop vectorises. Within
/// 1 ulp of libm; lanes with |x| > 102943 rad, inf, not-a-number, or a reduced angle within 2^-16 of 0 (beyond pi/4)
/// are recomputed by `f64::sin`/`f64::cos`.
#[inline(always)]
fn trig<const N: usize>(x: &[f64; N]) -> ([f64; N], [f64; N]) {{
    let (mut s, mut c, mut bad) = ([0.0f64; N], [0.0f64; N], [0u64; N]);
    for i in 0..N {{
        let xi = x[i];
        let t = xi * {invpio2} + {toint};
        let f = t - {toint};
        let r = xi - f * {p1};
        let w = f * {p1t};
        let y = r - w;
        let yl = (r - y) - w;
        let (z, v) = (y * y, y * y * y);
        let zz = z * z;
        let rs = {s2} + z * ({s3} + z * {s4}) + z * zz * ({s5} + z * {s6});
        let sn = y - ((z * (0.5 * yl - v * rs) - yl) - v * ({s1}));
        let rc = z * ({c1} + z * ({c2} + z * {c3})) + zz * zz * ({c4} + z * ({c5} + z * ({c6})));
        let (hz, w1) = (0.5 * z, 1.0 - 0.5 * z);
        let cn = w1 + (((1.0 - w1) - hz) + (z * rc - y * yl));
        let (nb, yb, sb, cb) = (t.to_bits(), y.to_bits(), sn.to_bits(), cn.to_bits());
        let d = nb.wrapping_sub(0x4338000000000000);
        let tiny = (((yb >> 52) & 0x7ff).wrapping_sub(1007) >> 63) & ((d | 0u64.wrapping_sub(d)) >> 63);
        bad[i] = (d.wrapping_add(0x10000) >> 17) | tiny;
        let odd = 0u64.wrapping_sub(nb & 1);
        s[i] = f64::from_bits(((sb & !odd) | (cb & odd)) ^ ((nb & 2) << 62));
        c[i] = f64::from_bits(((cb & !odd) | (sb & odd)) ^ ((nb.wrapping_add(1) & 2) << 62));
    }}
    if bad.iter().any(|&b| b != 0) {{
        for i in 0..N {{
            if bad[i] != 0 {{
                s[i] = x[i].sin();
                c[i] = x[i].cos();
            }}
        }}
    }}
    (s, c)
}}
"#;

/// A kernel's text with `{name}` replaced by the reduction and polynomial constants (`invpio2`, `toint`, `p1`,
/// `p1t`, `s1`..`s6`, `c1`..`c6`) or by `extra`'s, and `{{`, `}}` by braces (format!'s escapes, so the
/// templates read as the code they write).
fn fill(template: &str, extra: &[(&str, &str)]) -> String {
    let value = |name: &str| -> String {
        if let Some(&(_, v)) = extra.iter().find(|(n, _)| *n == name) {
            return v.to_string();
        }
        let index = |prefix: char| {
            name.strip_prefix(prefix)
                .and_then(|d| d.parse::<usize>().ok())
                .filter(|d| (1..=6).contains(d))
        };
        match (name, index('s'), index('c')) {
            (_, Some(d), _) => S[d - 1].to_string(),
            (_, _, Some(d)) => C[d - 1].to_string(),
            _ => k(&name.to_ascii_uppercase()).to_string(),
        }
    };
    let mut out = String::with_capacity(template.len() + 512);
    let mut rest = template;
    while let Some(at) = rest.find(['{', '}']) {
        out.push_str(&rest[..at]);
        let tail = &rest[at..];
        if tail.starts_with("{{") || tail.starts_with("}}") {
            out.push_str(&tail[..1]);
            rest = &tail[2..];
        } else {
            let end = tail.find('}').expect("a placeholder is closed");
            out.push_str(&value(&tail[1..end]));
            rest = &tail[end + 1..];
        }
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// floor(x 10^28) for 2^-60 < x < 2, exactly (x = m 2^e, so x 10^28 = m 5^28 2^(28 + e)).
    fn scaled(x: f64) -> u128 {
        let e = ((x.to_bits() >> 52) & 0x7ff) as i32 - 1075;
        let m = (x.to_bits() & ((1u64 << 52) - 1)) | (1u64 << 52);
        let shift = -(28 + e);
        assert!((0..128).contains(&shift));
        (m as u128 * 5u128.pow(28)) >> shift
    }

    /// The reduction constants are what the kernel relies on: P1 has at most 33 significant bits (so
    /// n P1 is exact for |n| < 2^20), and P1 + P1T is pi/2 within half an ulp of P1T (85 bits), checked
    /// against pi's decimal digits (pi/2 = 1.5707963267948966192313216916397514...).
    #[test]
    fn reduction_constants() {
        let p1: f64 = k("P1").parse().unwrap();
        let p1t: f64 = k("P1T").parse().unwrap();
        let mantissa = p1.to_bits() & ((1u64 << 52) - 1);
        assert!(
            mantissa.trailing_zeros() >= 52 - 32,
            "P1 has more than 33 bits"
        );
        let half_pi: u128 = 15_707_963_267_948_966_192_313_216_916;
        let tail = half_pi - scaled(p1);
        // ulp(P1T) = 2^-86 is 129 units of 1e-28; P1T must be within half of it (plus the floors)
        assert!(
            tail.abs_diff(scaled(p1t)) <= 66,
            "pi/2 - P1 = {tail}e-28, P1T = {}e-28",
            scaled(p1t)
        );
        let inv: f64 = k("INVPIO2").parse().unwrap();
        assert_eq!(inv, std::f64::consts::FRAC_2_PI);
        assert_eq!(k("TOINT").parse::<f64>().unwrap(), 1.5 * 2f64.powi(52));
    }
}
