//! How each language writes what the emitter produced: operands, statements, indexing, numbers and comments
//! (`Syntax`), and the textual count of an emitted body that the header's counts are checked against.

use super::emit::{EvalAngle, Func, Op, Operand, Stmt};
use crate::rules::cost::OpCounts;

/// Number literals by their bits, each formatted once.
type Numbers = crate::expr::fxhash::FxHashMap<u64, String>;

/// Language syntax for the shared statement renderer.
pub struct Syntax {
    /// `q[0]` (0) or `q(1)` (1).
    pub base: usize,
    pub open: char,
    pub close: char,
    /// Written after an index: TypeScript's `!`, so that the code checks under `noUncheckedIndexedAccess`.
    pub after_index: &'static str,
    /// Number literal.
    pub num: fn(f64) -> String,
    /// `sin(x)` in this language, given the argument text.
    pub sin: fn(&str) -> String,
    pub cos: fn(&str) -> String,
    /// sgn(x) in this language (-1, 0 or 1), given the argument text, written without spaced operators (it
    /// is no operation of the counts).
    pub sign: fn(&str) -> String,
}

impl Syntax {
    pub fn index(&self, array: &str, i: usize) -> String {
        let mut s = String::new();
        self.push_index(&mut s, array, i);
        s
    }

    /// `index` written at the end of `out` (the statements are appended, not formatted: most of a large
    /// export's text).
    pub fn push_index(&self, out: &mut String, array: &str, i: usize) {
        out.push_str(array);
        out.push(self.open);
        push_decimal(out, i + self.base);
        out.push(self.close);
        out.push_str(self.after_index);
    }

    pub fn operand(&self, f: &Func, o: &Operand) -> String {
        let mut s = String::new();
        self.push_operand(&mut s, f, o);
        s
    }

    pub fn push_operand(&self, out: &mut String, f: &Func, o: &Operand) {
        self.push_operand_with(out, f, o, None);
    }

    /// A number literal: negative ones in parentheses.
    fn literal(&self, c: f64) -> String {
        let s = (self.num)(c);
        if c < 0.0 {
            format!("({s})")
        } else {
            s
        }
    }

    /// `push_operand`, number literals taken from `numbers` when given (each formed once there).
    fn push_operand_with(
        &self,
        out: &mut String,
        f: &Func,
        o: &Operand,
        numbers: Option<&mut Numbers>,
    ) {
        match o {
            Operand::Const(c) => match numbers {
                Some(m) => out.push_str(m.entry(c.to_bits()).or_insert_with(|| self.literal(*c))),
                None => out.push_str(&self.literal(*c)),
            },
            Operand::Q(d) => self.push_index(out, "q", *d),
            Operand::Dq(d) => self.push_index(out, "dq", *d),
            Operand::Ddq(d) => self.push_index(out, "ddq", *d),
            Operand::SgnDq(d) => out.push_str(&(self.sign)(&self.index("dq", *d))),
            Operand::Tau(d) => self.push_index(out, "tau", *d),
            Operand::Param(p) => self.push_index(out, "params", *p),
            Operand::Trig(t) => out.push_str(&f.trig[*t].name),
            Operand::Formed(k) => out.push_str(&f.formed[*k].name),
            Operand::Tmp(k) => {
                out.push('x');
                push_decimal(out, *k);
            }
        }
    }

    /// Right-hand side of statement k: `a + b`, `a * b`, `-a` (binary operators spaced, unary minus not).
    pub fn stmt(&self, f: &Func, s: &Stmt) -> String {
        let mut out = String::new();
        self.push_stmt(&mut out, f, s);
        out
    }

    pub fn push_stmt(&self, out: &mut String, f: &Func, s: &Stmt) {
        self.push_stmt_with(out, f, s, None);
    }

    fn push_stmt_with(
        &self,
        out: &mut String,
        f: &Func,
        s: &Stmt,
        mut numbers: Option<&mut Numbers>,
    ) {
        match s {
            Stmt::Bin(op, a, b) => {
                let o = match op {
                    Op::Add => " + ",
                    Op::Sub => " - ",
                    Op::Mul => " * ",
                    Op::Div => " / ",
                };
                self.push_operand_with(out, f, a, numbers.as_deref_mut());
                out.push_str(o);
                self.push_operand_with(out, f, b, numbers.as_deref_mut());
            }
            Stmt::Neg(a) => {
                out.push('-');
                self.push_operand_with(out, f, a, numbers);
            }
        }
    }

    /// The argument of an evaluated angle, `q[1] + q[2]` (spaced binary operators).
    pub fn angle(&self, t: &EvalAngle) -> String {
        let mut arg = String::new();
        for (k, &(d, c)) in t.terms.iter().enumerate() {
            let q = self.index("q", d);
            let a = c.abs();
            if k == 0 {
                if c < 0.0 {
                    arg.push('-');
                }
            } else {
                arg.push_str(if c < 0.0 { " - " } else { " + " });
            }
            if a == 1.0 {
                arg.push_str(&q);
            } else {
                arg.push_str(&format!("{} * {q}", (self.num)(a)));
            }
        }
        if t.offset != 0.0 {
            if t.terms.is_empty() {
                arg.push_str(&(self.num)(t.offset));
            } else {
                arg.push_str(if t.offset < 0.0 { " - " } else { " + " });
                arg.push_str(&(self.num)(t.offset.abs()));
            }
        }
        arg
    }
}

/// Shortest round-trip float literal valid in C, Rust, JS, Python and MATLAB (`0.4318`, `1.0`, `1e-5`).
pub fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        // the graph never holds these for a valid model; keep the code compilable anyway
        "0.0".into()
    }
}

/// Count of `(mul, add, trig)` in an emitted body, by the textual rule the header counts follow: binary
/// operators are written ` * `, ` + `, ` - ` (spaced; unary minus and number exponents are not), and each
/// sine or cosine is one `sin(` / `cos(` call or one read of the kernel's results (` = sn[`, ` = cs[`).
pub fn count_text(body: &str) -> OpCounts {
    OpCounts {
        mul: body.matches(" * ").count() + body.matches(" / ").count(),
        add: body.matches(" + ").count() + body.matches(" - ").count(),
        trig: body.matches("sin(").count()
            + body.matches("cos(").count()
            + body.matches(" = sn[").count()
            + body.matches(" = cs[").count(),
    }
}

impl Syntax {
    /// The body lines of a target that calls its library's sine and cosine: those calls (an angle's argument
    /// written once, as `ang3`, when both functions take it), then `body_lines`.
    pub fn lines(&self, f: &Func, indent: &str, decl: &str, end: &str) -> String {
        let mut s = String::new();
        for (k, a) in f.angles.iter().enumerate() {
            let uses = f.trig.iter().filter(|t| t.angle == k).count();
            let arg = if a.is_joint() || uses < 2 {
                self.angle(a)
            } else {
                s.push_str(&format!(
                    "{indent}{decl}{} = {}{end}\n",
                    a.arg_name,
                    self.angle(a)
                ));
                a.arg_name.clone()
            };
            for t in f.trig.iter().filter(|t| t.angle == k) {
                let call = if t.sin {
                    (self.sin)(&arg)
                } else {
                    (self.cos)(&arg)
                };
                s.push_str(&format!("{indent}{decl}{} = {call}{end}\n", t.name));
            }
        }
        self.push_body_lines(&mut s, f, indent, decl, end, |_, _| {});
        s
    }

    /// The body lines every target shares after its sines and cosines: the sum formulas forming the compound
    /// angles, then one named intermediate per operation node, as `<indent><decl>name = rhs<end>`.
    pub fn body_lines(&self, f: &Func, indent: &str, decl: &str, end: &str) -> String {
        let mut s = String::new();
        self.push_body_lines(&mut s, f, indent, decl, end, |_, _| {});
        s
    }

    /// `body_lines` written at the end of `out`, with what `after(out, k)` writes right after intermediate k
    /// (a store of a result entry).
    pub fn push_body_lines(
        &self,
        out: &mut String,
        f: &Func,
        indent: &str,
        decl: &str,
        end: &str,
        mut after: impl FnMut(&mut String, usize),
    ) {
        // a large body repeats its numbers: each is formatted once
        let mut numbers = Numbers::default();
        for l in &f.formed {
            out.push_str(indent);
            out.push_str(decl);
            out.push_str(&l.name);
            out.push_str(" = ");
            self.push_stmt_with(out, f, &l.stmt, Some(&mut numbers));
            out.push_str(end);
            out.push('\n');
        }
        for (k, st) in f.stmts.iter().enumerate() {
            out.push_str(indent);
            out.push_str(decl);
            out.push('x');
            push_decimal(out, k);
            out.push_str(" = ");
            self.push_stmt_with(out, f, st, Some(&mut numbers));
            out.push_str(end);
            out.push('\n');
            after(out, k);
        }
    }

    /// Entry k of a function's result as text.
    pub fn entry(&self, f: &Func, k: usize) -> String {
        self.operand(f, &f.entries[k])
    }
}

/// `n` in decimal at the end of `out`, as `{n}` writes it.
pub fn push_decimal(out: &mut String, mut n: usize) {
    let mut digits = [0u8; 20];
    let mut at = digits.len();
    loop {
        at -= 1;
        digits[at] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    out.push_str(std::str::from_utf8(&digits[at..]).unwrap_or_default());
}

/// Every header line prefixed by a line-comment marker.
pub fn line_comment(lines: &[String], marker: &str) -> String {
    lines
        .iter()
        .map(|l| format!("{marker} {l}\n").replace(&format!("{marker} \n"), &format!("{marker}\n")))
        .collect()
}
