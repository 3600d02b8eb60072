//! The parameter map as code: a symbolic model in internal parameters (`--internal-parameters`) takes the
//! internal frames' XXk..Mk, and its export writes `internal_parameters(params) -> theta`, the constant linear
//! map from the URDF frames' ten parameters of each moved body to the internal frame's (the map the header
//! lists; g and the bodies whose frames did not move pass through), so a caller with URDF values computes the
//! model's parameters once.

use crate::expr::Var;
use crate::graph::{Graph, NodeId};
use crate::model::Model;
use crate::recursion::forms::{Choice, Output, OutputCode};

/// Whether the model's parameters are about internal frames that differ from the URDF's (then the map exists;
/// a model in base parameters takes combinations instead, whose definitions its header lists).
pub fn has_map(model: &Model) -> bool {
    !model.symbols.param_names.is_empty()
        && model.base.is_none()
        && model
            .robot
            .bodies
            .iter()
            .any(|b| b.frame.as_ref().is_some_and(|f| !f.urdf_parameters))
}

/// The output function of the map, if the model has one (every parameter, in the model's order).
pub fn code(model: &mut Model) -> Option<OutputCode> {
    if !has_map(model) {
        return None;
    }
    let np = model.symbols.param_names.len();
    let maps: Vec<Option<[[f64; 10]; 10]>> = model
        .robot
        .bodies
        .iter()
        .map(|b| {
            b.frame
                .as_ref()
                .filter(|f| !f.urdf_parameters)
                .map(|f| f.parameter_map())
        })
        .collect();
    let mut g = Graph::new();
    let vars: Vec<NodeId> = (0..np)
        .map(|p| {
            let v = model.symbols.intern(Var::Param(p as u32));
            g.var(v, &model.symbols)
        })
        .collect();
    let nodes: Vec<NodeId> = (0..np)
        .map(|i| {
            let (k, s) = (i / 10, i % 10);
            let Some(Some(map)) = maps.get(k) else {
                return vars[i];
            };
            let parts: Vec<(NodeId, f64)> = (0..10)
                .filter(|&t| map[s][t] != 0.0)
                .map(|t| {
                    let w = map[s][t];
                    let x = vars[10 * k + t];
                    if w.abs() == 1.0 {
                        (x, w)
                    } else {
                        let c = g.constant(w.abs());
                        (g.mul(c, x), w.signum())
                    }
                })
                .collect();
            g.signed_sum(&parts)
        })
        .collect();
    let counts = g.counts(&nodes, &model.symbols);
    Some(OutputCode {
        output: Output::Theta,
        chosen: Choice::Closed,
        closed: Some(counts),
        recursive: None,
        graph: g,
        nodes,
        recursion: None,
        mixed: None,
        in_base_parameters: false,
    })
}
