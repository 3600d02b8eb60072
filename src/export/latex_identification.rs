//! The identification model in LaTeX: the base parameters' definitions and the developed, reduced entries of
//! the regressor (`export --lang latex --outputs Y,Yb`).

use crate::export::latex::{broken_equation, equations_section, number, param_name};
use crate::export::names::latex_text;
use crate::expr::Poly;
use crate::identify::regressor::RegressorExpressions;
use crate::identify::Identification;
use crate::model::Model;
use crate::rules::numeric::UNIT_COEF_TOL;

/// The LaTeX sections of the identification model: the base parameters' definitions and the entries of Y
/// (reduced), for the document of `export --lang latex --outputs Y,Yb`.
pub fn latex_sections(
    model: &Model,
    id: &Identification,
    rx: &RegressorExpressions,
) -> Vec<String> {
    let mut defs = String::from("\\paragraph{Base parameters.} ");
    defs += &format!(
        "The {} identifiable combinations of the {} standard parameters ({}), with $P = Y\\,\\theta = \
         Y_b\\,\\theta_b$:\n",
        id.rank,
        id.params.len(),
        latex_text(&id.method_text())
    );
    for b in &id.base {
        let mut parts = Vec::new();
        for (i, &(j, k)) in b.terms.iter().enumerate() {
            let sign = match (i, k < 0.0) {
                (0, false) => "",
                (_, true) => "-",
                _ => "+",
            };
            let c = if (k.abs() - 1.0).abs() < UNIT_COEF_TOL {
                String::new()
            } else {
                format!("{}\\,", number(k.abs()))
            };
            let gap = if sign.is_empty() { "" } else { " " };
            parts.push(format!("{sign}{gap}{c}{}", param_name(&id.params[j])));
        }
        defs += &broken_equation(&param_name(&b.name), &parts);
    }
    if !id.unidentifiable.is_empty() {
        let u: Vec<String> = id
            .unidentifiable
            .iter()
            .map(|p| format!("${}$", param_name(p)))
            .collect();
        defs += &format!("Not identifiable (no effect on $P$): {}.\n\n", u.join(", "));
    }
    let mut sections = vec![defs];
    if let Some(why) = &rx.not_developed {
        sections.push(format!(
            "\\paragraph{{Regressor.}} Its entries are not developed: {}.\n",
            latex_text(why)
        ));
        return sections;
    }
    let mut m = model.clone();
    m.symbols = rx.symbols.clone();
    let rows: Vec<(String, &Poly)> = rx
        .entries
        .iter()
        .map(|e| {
            (
                format!("Y_{{{},{}}}", e.row + 1, param_name(&id.params[e.param])),
                &e.reduced,
            )
        })
        .collect();
    let intro = format!(
        "The entries $Y_{{i,\\,p}} = \\partial P_i / \\partial p$ of $P = Y\\,\\theta$, developed and reduced \
         ({} of {} non-zero; those not listed are zero). $Y_b = \\partial P / \\partial \\theta_b$, and \
         $Y = Y_b\\,G$ for the definitions $\\theta_b = G\\,\\theta$ above.",
        rx.entries.len(),
        rx.entries.len() + rx.zero,
    );
    sections.push(equations_section(&m, "Regressor.", &intro, &rows));
    sections
}
