//! Shared by the integration tests (native and wasm): reference fixtures embedded at compile time, so the
//! same test runs under `cargo test` and `wasm-pack test --node` (no file system in wasm).
#![allow(dead_code)]

use serde::Deserialize;
use symdyn::{Dynamics, State};

/// Pinocchio's derivatives and forward dynamics at random states (scripts/make_motion_fixtures.py).
#[derive(Deserialize)]
pub struct MotionFixture {
    pub name: String,
    pub dof_names: Vec<String>,
    pub states: Vec<MotionState>,
}

#[derive(Deserialize)]
pub struct MotionState {
    pub q: Vec<f64>,
    pub dq: Vec<f64>,
    pub ddq: Vec<f64>,
    pub dtau_dq: Vec<Vec<f64>>,
    pub dtau_dv: Vec<Vec<f64>>,
    pub tau_fd: Vec<f64>,
    pub ddq_fd: Vec<f64>,
}

#[derive(Deserialize)]
pub struct Fixture {
    pub name: String,
    pub dof_names: Vec<String>,
    pub states: Vec<RefState>,
}

#[derive(Deserialize)]
pub struct RefState {
    pub q: Vec<f64>,
    pub dq: Vec<f64>,
    pub ddq: Vec<f64>,
    pub tau: Vec<f64>,
    #[serde(rename = "M")]
    pub m: Vec<Vec<f64>>,
    pub g: Vec<f64>,
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    pub n: Vec<f64>,
}

impl RefState {
    pub fn state(&self) -> State {
        State {
            q: self.q.clone(),
            dq: self.dq.clone(),
            ddq: self.ddq.clone(),
        }
    }
}

/// (URDF text, fixture) of a reference robot under tests/data.
#[macro_export]
macro_rules! reference {
    ($name:literal) => {
        (
            include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/reference/urdf/",
                $name,
                ".urdf"
            )),
            serde_json::from_str::<common::Fixture>(include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/reference/fixtures/",
                $name,
                ".json"
            )))
            .expect("fixture parses"),
        )
    };
}

/// A URDF of tests/data/reframed/ (scripts/make_reframed_robots.py: every moving link's frame turned about its
/// joint axis and shifted along it; the same dynamics as the original).
#[macro_export]
macro_rules! reframed {
    ($n:literal) => {
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/reframed/",
            $n,
            ".urdf"
        ))
    };
}

/// (URDF text, fixture) of a robot whose fixture the project's script made (tests/data/fixtures).
#[macro_export]
macro_rules! project_fixture {
    ($urdf:literal, $name:literal) => {
        (
            include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", $urdf)),
            serde_json::from_str::<common::Fixture>(include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/fixtures/",
                $name,
                ".json"
            )))
            .expect("fixture parses"),
        )
    };
}

/// |a - b| <= rel * max(|b|, 1e-1 scale) or <= abs: 1e-9 relative, 1e-10 absolute near zero.
pub fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(scale * 1e-3) || (a - b).abs() <= 1e-10
}

pub fn scale_of(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |s: f64, x| s.max(x.abs()))
}

pub fn assert_vec(what: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    let s = scale_of(want);
    for (i, (a, b)) in got.iter().zip(want).enumerate() {
        assert!(
            close(*a, *b, s),
            "{what}[{i}]: got {a}, want {b} (diff {:e})",
            a - b
        );
    }
}

pub fn assert_mat(what: &str, got: &[Vec<f64>], want: &[Vec<f64>]) {
    assert_eq!(got.len(), want.len(), "{what}: rows");
    for (i, (ra, rb)) in got.iter().zip(want).enumerate() {
        assert_eq!(ra.len(), rb.len(), "{what}: columns of row {i}");
    }
    let s = want.iter().map(|r| scale_of(r)).fold(0.0, f64::max);
    for (i, (ra, rb)) in got.iter().zip(want).enumerate() {
        for (j, (a, b)) in ra.iter().zip(rb).enumerate() {
            assert!(
                close(*a, *b, s),
                "{what}[{i}][{j}]: got {a}, want {b} (diff {:e})",
                a - b
            );
        }
    }
}

/// The model's quantities agree with Pinocchio's at a reference state.
pub fn assert_dynamics(ctx: &str, d: &Dynamics, r: &RefState) {
    assert_vec(&format!("{ctx} tau"), &d.tau, &r.tau);
    assert_vec(&format!("{ctx} g"), &d.g, &r.g);
    assert_vec(&format!("{ctx} n"), &d.n, &r.n);
    assert_mat(&format!("{ctx} M"), &d.m, &r.m);
    assert_mat(&format!("{ctx} C"), &d.c, &r.c);
}

/// xorshift64*: deterministic random numbers, the same natively and in wasm (no proptest there).
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// Uniform in [-a, a).
    pub fn sym(&mut self, a: f64) -> f64 {
        let u = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        a * (2.0 * u - 1.0)
    }

    pub fn vec(&mut self, n: usize, a: f64) -> Vec<f64> {
        (0..n).map(|_| self.sym(a)).collect()
    }

    /// q in [-pi, pi), q' in [-2, 2), q'' in [-3, 3).
    pub fn state(&mut self, n: usize) -> State {
        State {
            q: self.vec(n, std::f64::consts::PI),
            dq: self.vec(n, 2.0),
            ddq: self.vec(n, 3.0),
        }
    }
}

impl Fixture {
    /// The fixture in another DOF order (`names`, e.g. symdyn's), matched by joint name: Pinocchio visits a
    /// link's children in alphabetical order of joint name, symdyn in declaration order.
    pub fn reordered(mut self, names: &[String]) -> Fixture {
        let p: Vec<usize> = names
            .iter()
            .map(|n| {
                self.dof_names
                    .iter()
                    .position(|m| m == n)
                    .unwrap_or_else(|| panic!("{}: DOF {n} not in the fixture", self.name))
            })
            .collect();
        assert_eq!(p.len(), self.dof_names.len(), "{}: DOF count", self.name);
        let v = |x: &Vec<f64>| p.iter().map(|&i| x[i]).collect::<Vec<f64>>();
        let m = |x: &Vec<Vec<f64>>| {
            p.iter()
                .map(|&i| p.iter().map(|&j| x[i][j]).collect())
                .collect::<Vec<Vec<f64>>>()
        };
        for s in &mut self.states {
            *s = RefState {
                q: v(&s.q),
                dq: v(&s.dq),
                ddq: v(&s.ddq),
                tau: v(&s.tau),
                m: m(&s.m),
                g: v(&s.g),
                c: m(&s.c),
                n: v(&s.n),
            };
        }
        self.dof_names = names.to_vec();
        self
    }
}

/// An identity pair left in `p`, found by brute force over every pair of addends (independent of the matcher
/// under test): after the factors both addends share are divided out, the rest is {sin²x, cos²x},
/// {sin x cos y, cos x sin y} or {cos x cos y, sin x sin y} for angles x != y (any coefficients).
pub fn identity_pair_left(p: &symdyn::expr::Poly, s: &symdyn::expr::Symbols) -> Option<String> {
    use std::collections::BTreeMap;
    let split = |m: &symdyn::expr::Mono| -> BTreeMap<u32, u32> { m.factors().collect() };
    let monos: Vec<BTreeMap<u32, u32>> = p.terms.iter().map(|(m, _)| split(m)).collect();
    for a in 0..monos.len() {
        for b in a + 1..monos.len() {
            let (x, y) = (&monos[a], &monos[b]);
            // the parts that differ: factor -> degree beyond the common part
            let rest = |x: &BTreeMap<u32, u32>, y: &BTreeMap<u32, u32>| -> Vec<(u32, u32)> {
                x.iter()
                    .filter_map(|(v, d)| {
                        let e = y.get(v).copied().unwrap_or(0);
                        (*d > e).then(|| (*v, d - e))
                    })
                    .collect()
            };
            let (ra, rb) = (rest(x, y), rest(y, x));
            let trig = |r: &[(u32, u32)]| -> Option<Vec<(u32, bool, u32)>> {
                r.iter()
                    .map(|&(v, d)| s.trig_of(v).map(|(angle, sine)| (angle, sine, d)))
                    .collect()
            };
            let (Some(ta), Some(tb)) = (trig(&ra), trig(&rb)) else {
                continue;
            };
            let hit = match (ta.as_slice(), tb.as_slice()) {
                // sin²x and cos²x of the same angle
                ([(x1, s1, 2)], [(x2, s2, 2)]) => x1 == x2 && s1 != s2,
                // two factors each, on the same two angles, each angle switching sin <-> cos
                ([(x1, s1, 1), (y1, t1, 1)], [(x2, s2, 1), (y2, t2, 1)]) => {
                    x1 != y1 && x1 == x2 && y1 == y2 && s1 != s2 && t1 != t2
                }
                _ => false,
            };
            if hit {
                return Some(format!("{:?} and {:?}", p.terms[a], p.terms[b]));
            }
        }
    }
    None
}

/// Whether every tool must be there (CI: `SYMDYN_REQUIRE_TOOLS` set and not `0`, as the Node helpers read it).
pub fn tools_required() -> bool {
    std::env::var("SYMDYN_REQUIRE_TOOLS").is_ok_and(|v| !v.is_empty() && v != "0")
}

/// Whether `tool --version` runs. A missing tool fails the test when SYMDYN_REQUIRE_TOOLS is set (CI) and is
/// reported loudly otherwise.
#[cfg(not(target_family = "wasm"))]
pub fn have_tool(tool: &str) -> bool {
    let ok = std::process::Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        ok || !tools_required(),
        "`{tool}` not found (SYMDYN_REQUIRE_TOOLS is set)"
    );
    if !ok {
        eprintln!(
            "\n!!!!!!!! SKIPPED: `{tool}` not found; what it checks is NOT checked !!!!!!!!\n"
        );
    }
    ok
}

/// Whether python3 can import numpy (the NumPy export's checks): like `have_tool`, a failure when
/// SYMDYN_REQUIRE_TOOLS is set and a loud skip otherwise.
#[cfg(not(target_family = "wasm"))]
#[allow(dead_code)]
pub fn have_numpy() -> bool {
    let ok = std::process::Command::new("python3")
        .args(["-c", "import numpy"])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        ok || !tools_required(),
        "numpy is not importable by python3 (SYMDYN_REQUIRE_TOOLS is set)"
    );
    if !ok {
        eprintln!(
            "\n!!!!!!!! SKIPPED: numpy not importable; the NumPy export is NOT checked !!!!!!!!\n"
        );
    }
    ok
}

/// Compile the LaTeX document `doc` as `name`.tex with pdflatex (in target/export-tests/pdflatex) and assert
/// that it compiles and that no row runs off the page (no overfull box wider than 1 pt). Returns false, having
/// done nothing, when pdflatex is missing and SYMDYN_REQUIRE_TOOLS is not set (`have_tool`).
#[cfg(not(target_family = "wasm"))]
#[allow(dead_code)]
pub fn assert_latex_fits_page(name: &str, doc: &str) -> bool {
    if !have_tool("pdflatex") {
        return false;
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/export-tests/pdflatex");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(format!("{name}.tex")), doc).unwrap();
    let o = std::process::Command::new("pdflatex")
        .current_dir(&dir)
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            &format!("{name}.tex"),
        ])
        .output()
        .expect("pdflatex runs");
    let log = std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap_or_default();
    assert!(
        o.status.success(),
        "{name}: pdflatex failed:\n{}",
        &log[log.len().saturating_sub(3000)..]
    );
    let widest = log
        .lines()
        .filter_map(|l| l.strip_prefix("Overfull \\hbox ("))
        .filter_map(|l| l.split("pt").next()?.parse::<f64>().ok())
        .fold(0.0f64, f64::max);
    assert!(widest <= 1.0, "{name}: a row runs {widest} pt off the page");
    true
}

/// How the tests compile exported C: C99, every warning an error (exported code must be clean under them).
pub const C_FLAGS: [&str; 6] = [
    "-std=c99",
    "-Wall",
    "-Wextra",
    "-Werror",
    "-pedantic",
    "-O0",
];

/// A fresh directory for exported code and its driver: target/export-tests/<lang>/<label>/.
#[cfg(not(target_family = "wasm"))]
pub fn out_dir(lang: &str, label: &str) -> std::path::PathBuf {
    let d = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/export-tests")
        .join(lang)
        .join(label);
    std::fs::create_dir_all(&d).expect("create test dir");
    d
}

/// Run a command; fail the test unless it exits with success. Returns its standard output.
#[cfg(not(target_family = "wasm"))]
pub fn run(cmd: &mut std::process::Command, what: &str) -> String {
    let o = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot run: {e}"));
    assert!(
        o.status.success(),
        "{what} failed:\n{}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
            .chars()
            .take(4000)
            .collect::<String>()
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The numbers of each line a driver printed as "label x1 x2 ...", the label dropped.
pub fn printed_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|x| x.parse().expect("number"))
                .collect()
        })
        .collect()
}

/// Numbers as a comma-separated literal list, each exactly (shortest round-trip form).
pub fn nums(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// TypeScript minus its type annotations (node 20 cannot run .ts): the annotations symdyn writes.
pub fn strip_ts(ts: &str) -> String {
    ts.replace(": ArrayLike<number>", "")
        .replace("): Float64Array {", ") {")
        .replace("): { P: Float64Array; sigma: Float64Array } {", ") {")
        .replace(
            "): { dtau_dq: Float64Array; dtau_ddq: Float64Array } {",
            ") {",
        )
        .replace(": number =", " =")
        .replace("]!", "]")
}

/// A nested literal of rows (`[[..], [..]]`, `{{..}, {..}}`), each number exactly.
pub fn table<'a>(rows: impl IntoIterator<Item = &'a Vec<f64>>, open: &str, close: &str) -> String {
    let rows: Vec<String> = rows
        .into_iter()
        .map(|r| format!("{open}{}{close}", nums(r)))
        .collect();
    format!("{open}{}{close}", rows.join(", "))
}
