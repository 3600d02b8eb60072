//! The forms of a model that export and statistics read: the output functions (each in its chosen form, with
//! the costs of both) and the reduction's phases. Types only, so `model` and `reduce` can both use them.

use crate::graph::{Graph, NodeId};
use crate::rules::cost::OpCounts;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Output {
    /// Inverse dynamics P(q, q', q'') (vector).
    P,
    /// Inertia matrix H(q) (matrix, row-major; symmetric).
    H,
    /// Gravity vector h_G(q).
    #[serde(rename = "hG")]
    HG,
    /// Coriolis/centrifugal vector n(q, q') = C(q, q') q'.
    #[serde(rename = "n")]
    N,
    /// Christoffel matrix C(q, q') (row-major).
    C,
    /// Nonlinear effects h(q, q') = n + h_G (P at q'' = 0).
    #[serde(rename = "h")]
    Nle,
    /// Closed chains: the matrix of chain closure B(q) = -J^T (DOF x constraint rows, row-major).
    B,
    /// Closed chains: the closure residual phi(q) (one entry per constraint row).
    #[serde(rename = "phi")]
    Phi,
    /// Closed chains: the constraint Jacobian J(q) (constraint rows x DOF, row-major).
    J,
    /// Closed chains: the closed-chain inverse dynamics (q, q', q'') -> (P, sigma), with its linear solve.
    #[serde(rename = "Pc")]
    Pc,
    /// Identification: the regressor Y(q, q', q'') with P = Y theta (DOF x standard parameters, row-major).
    Y,
    /// Identification: the base regressor Y_b with P = Y_b theta_b (DOF x base parameters).
    #[serde(rename = "Yb")]
    Yb,
    /// A symbolic model in internal parameters (`--internal-parameters`): its parameter vector from the URDF
    /// frames' (the constant linear map of `robot::frames::FrameChange::parameter_map`, g unchanged).
    #[serde(rename = "theta")]
    Theta,
    /// A floating base: the centroidal momentum matrix A_G(q) (6 x DOF, row-major), h_G = A_G v about the
    /// centre of mass in world-aligned axes, linear then angular (Pinocchio's `computeCentroidalMap`).
    Ag,
}

/// What each output is, in one place: its user name, the exported function and result names, whether its
/// result is a matrix, and whether it reads q' and q''.
struct Row {
    name: &'static str,
    function: &'static str,
    result: &'static str,
    matrix: bool,
    dq: bool,
    ddq: bool,
}

const fn row(
    name: &'static str,
    function: &'static str,
    result: &'static str,
    matrix: bool,
    dq: bool,
    ddq: bool,
) -> Row {
    Row {
        name,
        function,
        result,
        matrix,
        dq,
        ddq,
    }
}

/// In the order of `Output`'s variants.
#[rustfmt::skip]
const TABLE: [Row; 14] = [
    //   name     function                    result   matrix dq     ddq
    row("P",     "inverse_dynamics",         "tau",   false, true,  true),
    row("H",     "inertia_matrix",           "H",     true,  false, false),
    row("hG",    "gravity",                  "hG",    false, false, false),
    row("n",     "coriolis",                 "n",     false, true,  false),
    row("C",     "christoffel",              "C",     true,  true,  false),
    row("h",     "nonlinear_effects",        "h",     false, true,  false),
    row("B",     "closure_matrix",           "B",     true,  false, false),
    row("phi",   "closure_residual",         "phi",   false, false, false),
    row("J",     "closure_jacobian",         "J",     true,  false, false),
    row("Pc",    "closed_inverse_dynamics",  "P",     false, true,  true),
    row("Y",     "regressor",                "Y",     true,  true,  true),
    row("Yb",    "base_regressor",           "Yb",    true,  true,  true),
    row("theta", "internal_parameters",      "theta", false, false, false),
    row("Ag",    "centroidal_momentum_matrix", "Ag",  true,  false, false),
];

impl Output {
    pub const ALL: [Output; 6] = [
        Output::P,
        Output::H,
        Output::HG,
        Output::N,
        Output::C,
        Output::Nle,
    ];

    /// The outputs of a closed chain's closure (exported for mechanisms with loops).
    pub const CLOSURE: [Output; 4] = [Output::B, Output::Phi, Output::J, Output::Pc];

    /// The identification outputs (exported when asked for: `--outputs Y,Yb`).
    pub const IDENTIFICATION: [Output; 2] = [Output::Y, Output::Yb];

    /// The parameter map of a symbolic model in internal parameters (exported with it by default).
    pub const PARAMETERS: [Output; 1] = [Output::Theta];

    /// The outputs of a floating base (exported with it by default).
    pub const FLOATING: [Output; 1] = [Output::Ag];

    /// The output's row of `TABLE`.
    fn row(self) -> &'static Row {
        &TABLE[self as usize]
    }

    /// Its name for users (CLI `--outputs`, JS `outputs`).
    pub fn name(self) -> &'static str {
        self.row().name
    }

    /// The exported function's name, without the robot's prefix.
    pub fn function_name(self) -> &'static str {
        self.row().function
    }

    /// The name of the exported function's result.
    pub fn result_name(self) -> &'static str {
        self.row().result
    }

    /// The output of a name, exactly as written (`h` and `H` are different outputs).
    pub fn parse(s: &str) -> Option<Output> {
        Output::ALL
            .into_iter()
            .chain(Output::CLOSURE)
            .chain(Output::IDENTIFICATION)
            .chain(Output::PARAMETERS)
            .chain(Output::FLOATING)
            .find(|o| o.name() == s)
    }

    pub fn is_matrix(self) -> bool {
        self.row().matrix
    }

    pub fn is_closure(self) -> bool {
        Output::CLOSURE.contains(&self)
    }

    /// Every output but the parameter map is a function of the joint positions.
    pub fn uses_q(self) -> bool {
        self != Output::Theta
    }

    pub fn uses_dq(self) -> bool {
        self.row().dq
    }

    pub fn uses_ddq(self) -> bool {
        self.row().ddq
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Choice {
    Closed,
    Recursive,
    /// Some entries from the closed form, the others from the recursion (`reduce::mixed`).
    Mixed,
}

/// One output function in its chosen form.
#[derive(Clone, Debug, Serialize)]
pub struct OutputCode {
    pub output: Output,
    pub chosen: Choice,
    /// Cost of the closed form, when its expressions are developed.
    pub closed: Option<OpCounts>,
    /// Cost of the customised recursion (every output has one).
    pub recursive: Option<OpCounts>,
    /// The chosen form: `nodes` are the entries (vector, or matrix row-major).
    pub graph: Graph,
    pub nodes: Vec<NodeId>,
    /// The recursion, kept when the closed or the mixed form is chosen (so the choice can be made again).
    #[serde(skip)]
    pub recursion: Option<(Graph, Vec<NodeId>)>,
    /// Cost of the mixed form and the entries (indices into `nodes`) it takes from the closed form, when it
    /// is chosen.
    pub mixed: Option<(OpCounts, Vec<usize>)>,
    /// The recursion is the model's in base parameters (`Model::recursive_forms`; a symbolic model computes
    /// them from its own parameters first), not its standard parameters' (the same function; the export's
    /// header says which).
    #[serde(skip)]
    pub in_base_parameters: bool,
}

impl OutputCode {
    /// The recursive form of the output (graph and entries).
    pub fn recursive_form(&self) -> (&Graph, &[NodeId]) {
        match (&self.recursion, self.chosen) {
            (Some((g, n)), _) => (g, n),
            _ => (&self.graph, &self.nodes),
        }
    }
}
