//! Golden files: tests/golden/<robot>/<target>.<ext> for LaTeX and code, compared exactly; regenerated when
//! SYMDYN_BLESS=1. The numbers the code computes are checked by tests/export_code.rs (same robots, same
//! code); the LaTeX goldens are read back here by a parser of their own (the subset symdyn writes: signed
//! addends of a number times powers of abbreviations, \sin/\cos of sums of q_i, \dot{q}_i and \ddot{q}_i) and
//! evaluated at Pinocchio's states: P = tau, H = M, h_G = g and sum C_ijk q'_j q'_k = n.
#![cfg(not(target_family = "wasm"))]

mod common;

use std::collections::HashMap;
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

/// A LaTeX document of symdyn's read back: its DOF (joint names in order), its abbreviations (name -> angle)
/// and its expressions (name -> addends).
struct Document {
    joints: Vec<String>,
    abbreviations: HashMap<String, Trig>,
    expressions: Vec<(String, Vec<Addend>)>,
}

/// sin or cos of sum_i a_i q_i + offset.
#[derive(Clone, Debug)]
struct Trig {
    sine: bool,
    angle: Vec<(usize, f64)>,
    offset: f64,
}

#[derive(Debug)]
enum Factor {
    Trig(Trig),
    Q(usize),
    Dq(usize),
    Ddq(usize),
}

#[derive(Debug)]
struct Addend {
    k: f64,
    factors: Vec<(Factor, i32)>,
}

/// A cursor over LaTeX text.
struct Reader<'a> {
    s: &'a str,
    at: usize,
}

impl<'a> Reader<'a> {
    fn new(s: &'a str) -> Self {
        Reader { s, at: 0 }
    }
    fn rest(&self) -> &'a str {
        &self.s[self.at..]
    }
    fn space(&mut self) {
        while self.rest().starts_with(' ') {
            self.at += 1;
        }
    }
    fn eat(&mut self, t: &str) -> bool {
        self.space();
        if self.rest().starts_with(t) {
            self.at += t.len();
            true
        } else {
            false
        }
    }
    fn expect(&mut self, t: &str) {
        assert!(
            self.eat(t),
            "expected {t:?} at {:?} (after {:?})",
            &self.rest()[..self.rest().len().min(60)],
            &self.s[self.at.saturating_sub(80)..self.at]
        );
    }
    fn done(&mut self) -> bool {
        self.space();
        self.rest().is_empty()
    }
    /// Digits and a point: 0.4318, 2, 9.81.
    fn decimal(&mut self) -> Option<f64> {
        self.space();
        let n = self
            .rest()
            .bytes()
            .take_while(|b| b.is_ascii_digit() || *b == b'.')
            .count();
        if n == 0 {
            return None;
        }
        let x = self.rest()[..n].parse().expect("a decimal");
        self.at += n;
        Some(x)
    }
    /// `{12}` or `{-5}`: a braced integer.
    fn braced_int(&mut self) -> i32 {
        self.expect("{");
        let n = self.rest().find('}').expect("closing brace");
        let v = self.rest()[..n]
            .trim()
            .parse()
            .expect("an integer in braces");
        self.at += n + 1;
        v
    }
    /// A magnitude: `0.4318`, `1.5 \cdot 10^{-7}`, `10^{-5}`.
    fn magnitude(&mut self) -> Option<f64> {
        if self.eat("10^") {
            return Some(10f64.powi(self.braced_int()));
        }
        let m = self.decimal()?;
        if self.eat("\\cdot") {
            self.expect("10^");
            return Some(m * 10f64.powi(self.braced_int()));
        }
        Some(m)
    }
    /// `q_{3}` -> DOF 2.
    fn q_index(&mut self) -> usize {
        self.expect("q_");
        (self.braced_int() - 1) as usize
    }
    /// `q_{2} - q_{3}`, `2 q_{1} + 0.1`: up to the closing `\right)`.
    fn angle(&mut self) -> (Vec<(usize, f64)>, f64) {
        let (mut terms, mut offset) = (Vec::new(), 0.0);
        let mut sign = if self.eat("-") { -1.0 } else { 1.0 };
        loop {
            let c = self.magnitude();
            if self.rest().trim_start().starts_with("q_") {
                terms.push((self.q_index(), sign * c.unwrap_or(1.0)));
            } else {
                offset += sign * c.expect("a number or q_i in an angle");
            }
            if self.eat("\\right)") {
                return (terms, offset);
            }
            sign = if self.eat("+") {
                1.0
            } else {
                self.expect("-");
                -1.0
            };
        }
    }
    /// `\sin\left(...\right)` or `\cos\left(...\right)`.
    fn trig(&mut self) -> Option<Trig> {
        let sine = if self.eat("\\sin") {
            true
        } else if self.eat("\\cos") {
            false
        } else {
            return None;
        };
        self.expect("\\left(");
        let (angle, offset) = self.angle();
        Some(Trig {
            sine,
            angle,
            offset,
        })
    }
    /// `^{2}` after a factor, else 1.
    fn power(&mut self) -> i32 {
        if self.rest().starts_with("^") {
            self.at += 1;
            self.braced_int()
        } else {
            1
        }
    }
    /// One factor of an addend, if one follows.
    fn factor(&mut self, abbreviations: &HashMap<String, Trig>) -> Option<(Factor, i32)> {
        self.space();
        let f = if let Some(t) = self.trig() {
            Factor::Trig(t)
        } else if self.eat("\\ddot{q}_") {
            Factor::Ddq((self.braced_int() - 1) as usize)
        } else if self.eat("\\dot{q}_") {
            Factor::Dq((self.braced_int() - 1) as usize)
        } else if self.rest().starts_with("q_") {
            Factor::Q(self.q_index())
        } else if let Some(name) = abbreviations
            .keys()
            .filter(|a| self.rest().starts_with(a.as_str()))
            .max_by_key(|a| a.len())
            .cloned()
        {
            self.at += name.len();
            Factor::Trig(abbreviations[&name].clone())
        } else {
            return None;
        };
        Some((f, self.power()))
    }
    /// The signed addends of a right-hand side.
    fn addends(&mut self, abbreviations: &HashMap<String, Trig>) -> Vec<Addend> {
        let mut out = Vec::new();
        let mut first = true;
        while !self.done() {
            let sign = if self.eat("-") {
                -1.0
            } else {
                assert!(
                    self.eat("+") || first,
                    "a sign between addends at {:?}",
                    self.rest()
                );
                1.0
            };
            first = false;
            let k = sign * self.magnitude().unwrap_or(1.0);
            let mut factors = Vec::new();
            while let Some(f) = self.factor(abbreviations) {
                factors.push(f);
            }
            let next = self.rest().trim_start();
            assert!(
                next.is_empty() || next.starts_with('+') || next.starts_with('-'),
                "unread LaTeX after an addend: {:?}",
                &next[..next.len().min(60)]
            );
            out.push(Addend { k, factors });
        }
        out
    }
}

impl Document {
    fn parse(tex: &str) -> Document {
        let joints = tex
            .lines()
            .filter_map(|l| l.strip_prefix("\\item $q_{"))
            .map(|l| {
                let name = l.split("joint \\texttt{").nth(1).expect("a joint name");
                name[..name.find('}').expect("}")].replace("\\_", "_")
            })
            .collect();
        // the blocks between \begin{align*} and \end{align*}: the first lists the abbreviations
        let blocks: Vec<&str> = tex
            .split("\\begin{align*}")
            .skip(1)
            .map(|b| b.split("\\end{align*}").next().expect("closed"))
            .collect();
        let mut abbreviations = HashMap::new();
        let mut expressions = Vec::new();
        let (abbr, exprs) = match tex.contains("\\paragraph{Abbreviations.}") {
            true => (Some(blocks[0]), &blocks[1..]),
            false => (None, &blocks[..]),
        };
        // `c_{1} = \cos\left(q_{1}\right), \quad s_{2} = ... \\` line by line
        for item in abbr
            .into_iter()
            .flat_map(|b| b.split("\\\\"))
            .flat_map(|l| l.split(", \\quad"))
        {
            let item = item.trim();
            let Some((name, rhs)) = item.split_once(" = ") else {
                continue;
            };
            let mut r = Reader::new(rhs.trim());
            let t = r.trig().expect("an abbreviation is a sine or cosine");
            assert!(r.done(), "{item}");
            abbreviations.insert(name.trim().to_string(), t);
        }
        for b in exprs {
            let (name, rhs) = b.split_once("&=").expect("NAME &= ...");
            let rhs = rhs
                .replace("\\\\", " ")
                .replace("&\\quad", " ")
                .replace('\n', " ");
            let mut r = Reader::new(&rhs);
            expressions.push((name.trim().to_string(), r.addends(&abbreviations)));
        }
        Document {
            joints,
            abbreviations,
            expressions,
        }
    }
}

/// The value of the addends at (q, q', q'') and the sum of their magnitudes (the scale of rounding).
fn value(addends: &[Addend], q: &[f64], dq: &[f64], ddq: &[f64]) -> (f64, f64) {
    let mut sum = 0.0;
    let mut scale = 0.0;
    for a in addends {
        let mut x = a.k;
        for (f, p) in &a.factors {
            let v = match f {
                Factor::Trig(t) => {
                    let th: f64 = t.angle.iter().map(|(i, c)| c * q[*i]).sum::<f64>() + t.offset;
                    if t.sine {
                        th.sin()
                    } else {
                        th.cos()
                    }
                }
                Factor::Q(i) => q[*i],
                Factor::Dq(i) => dq[*i],
                Factor::Ddq(i) => ddq[*i],
            };
            x *= v.powi(*p);
        }
        sum += x;
        scale += x.abs();
    }
    (sum, scale)
}

/// `H_{12}` -> ("H", [0, 1]); `h_{G,2}` -> ("hG", [1]).
fn latex_name(name: &str) -> (&'static str, Vec<usize>) {
    let digits = |s: &str| -> Vec<usize> {
        s.chars()
            .map(|c| c.to_digit(10).expect("a digit") as usize - 1)
            .collect()
    };
    if let Some(i) = name.strip_prefix("h_{G,").and_then(|r| r.strip_suffix('}')) {
        return ("hG", digits(i));
    }
    let (k, rest) = name.split_once("_{").expect("X_{...}");
    let ix = digits(rest.strip_suffix('}').expect("}"));
    (
        match k {
            "P" => "P",
            "H" => "H",
            "C" => "C",
            other => panic!("unknown expression {other}"),
        },
        ix,
    )
}

/// Every expression of the LaTeX golden of `robot` at every state of its Pinocchio fixture.
fn latex_values_match(robot: &str, tex: &str, fx: &common::Fixture) -> Result<usize, String> {
    let doc = Document::parse(tex);
    assert_eq!(
        doc.joints, fx.dof_names,
        "{robot}: DOF order of the document"
    );
    let n = doc.joints.len();
    let mut checked = 0;
    for (si, st) in fx.states.iter().enumerate() {
        let (q, dq, ddq) = (&st.q, &st.dq, &st.ddq);
        // what the document says, expression by expression (absent ones are zero)
        let mut p = vec![(0.0, 0.0); n];
        let mut h = vec![vec![(0.0, 0.0); n]; n];
        let mut g = vec![(0.0, 0.0); n];
        let mut nv = vec![(0.0, 0.0); n];
        for (name, addends) in &doc.expressions {
            let (v, s) = value(addends, q, dq, ddq);
            match latex_name(name) {
                ("P", ix) => p[ix[0]] = (v, s),
                ("H", ix) => {
                    h[ix[0]][ix[1]] = (v, s);
                    h[ix[1]][ix[0]] = (v, s);
                }
                ("hG", ix) => g[ix[0]] = (v, s),
                ("C", ix) => {
                    let w = dq[ix[1]] * dq[ix[2]];
                    nv[ix[0]].0 += v * w;
                    nv[ix[0]].1 += s * w.abs();
                }
                _ => unreachable!(),
            }
        }
        let mut check = |what: String, (got, scale): (f64, f64), want: f64| {
            checked += 1;
            // 12 significant digits per coefficient: rounding of at most 1e-11 of each addend's size
            if (got - want).abs() > 1e-9 * scale.max(1e-3) + 1e-12 {
                return Err(format!(
                    "{robot} state {si} {what}: LaTeX gives {got}, Pinocchio {want}"
                ));
            }
            Ok(())
        };
        for i in 0..n {
            check(format!("P{}", i + 1), p[i], st.tau[i])?;
            check(format!("hG{}", i + 1), g[i], st.g[i])?;
            check(format!("C q' q' row {}", i + 1), nv[i], st.n[i])?;
            for (j, (&hij, &mij)) in h[i].iter().zip(&st.m[i]).enumerate() {
                check(format!("H{}{}", i + 1, j + 1), hij, mij)?;
            }
        }
    }
    Ok(checked)
}

#[test]
fn latex_goldens_evaluate_to_pinocchio() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    for (robot, fx) in [
        (
            "planar2r",
            project_fixture!("robots/planar2r.urdf", "planar2r").1,
        ),
        (
            "puma560",
            project_fixture!("robots/puma560.urdf", "puma560").1,
        ),
    ] {
        let tex = std::fs::read_to_string(dir.join(robot).join("latex.tex")).expect("golden");
        let doc = Document::parse(&tex);
        assert!(
            !doc.abbreviations.is_empty() && doc.expressions.len() > 4,
            "{robot}: parsed nothing"
        );
        let checked = latex_values_match(robot, &tex, &fx).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            checked,
            fx.states.len() * (3 + fx.dof_names.len()) * fx.dof_names.len()
        );
        // the check can fail: one coefficient changed in its 4th digit is caught
        let first = &doc.expressions[0].1[0];
        let k = format!("{}", first.k.abs());
        let start = tex.find("&=").expect("an expression");
        let at = start
            + tex[start..]
                .find(&k)
                .expect("the first coefficient as written");
        let changed = format!(
            "{}{}{}",
            &tex[..at],
            first.k.abs() * 1.001,
            &tex[at + k.len()..]
        );
        assert!(
            latex_values_match(robot, &changed, &fx).is_err(),
            "{robot}: a changed coefficient went unnoticed"
        );
    }
}
