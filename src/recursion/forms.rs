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
    /// The derivatives of P: dP/dq and dP/dq' (DOF x DOF each, row-major, entry [i*n + j] = dP_i/dx_j; dP/dq''
    /// is H), two results of one function.
    #[serde(rename = "dP")]
    DP,
    /// Forward dynamics q'' = H^-1 (tau - h) (a closed chain's with its constraints, tau at the driven joints).
    FD,
}

/// What each output is, in one place: its user name, the exported function and result names (a function with
/// two results fills them in order, each of the shape of the output), whether its result is a matrix, and
/// whether it reads q', q'' and the joint forces tau.
struct Row {
    name: &'static str,
    function: &'static str,
    results: &'static [&'static str],
    matrix: bool,
    dq: bool,
    ddq: bool,
    tau: bool,
}

const fn row(
    name: &'static str,
    function: &'static str,
    results: &'static [&'static str],
    matrix: bool,
    rates: (bool, bool, bool),
) -> Row {
    Row {
        name,
        function,
        results,
        matrix,
        dq: rates.0,
        ddq: rates.1,
        tau: rates.2,
    }
}

const T: bool = true;
const F: bool = false;

/// In the order of `Output`'s variants.
#[rustfmt::skip]
const TABLE: [Row; 16] = [
    //   name     function                        results                    matrix (dq, ddq, tau)
    row("P",     "inverse_dynamics",             &["tau"],                  F, (T, T, F)),
    row("H",     "inertia_matrix",               &["H"],                    T, (F, F, F)),
    row("hG",    "gravity",                      &["hG"],                   F, (F, F, F)),
    row("n",     "coriolis",                     &["n"],                    F, (T, F, F)),
    row("C",     "christoffel",                  &["C"],                    T, (T, F, F)),
    row("h",     "nonlinear_effects",            &["h"],                    F, (T, F, F)),
    row("B",     "closure_matrix",               &["B"],                    T, (F, F, F)),
    row("phi",   "closure_residual",             &["phi"],                  F, (F, F, F)),
    row("J",     "closure_jacobian",             &["J"],                    T, (F, F, F)),
    row("Pc",    "closed_inverse_dynamics",      &["P"],                    F, (T, T, F)),
    row("Y",     "regressor",                    &["Y"],                    T, (T, T, F)),
    row("Yb",    "base_regressor",               &["Yb"],                   T, (T, T, F)),
    row("theta", "internal_parameters",          &["theta"],                F, (F, F, F)),
    row("Ag",    "centroidal_momentum_matrix",   &["Ag"],                   T, (F, F, F)),
    row("dP",    "inverse_dynamics_derivatives", &["dtau_dq", "dtau_ddq"],  T, (T, T, F)),
    row("FD",    "forward_dynamics",             &["ddq"],                  F, (T, F, T)),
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

    /// From the model to motion: the derivatives of P and the forward dynamics (exported when asked for).
    pub const MOTION: [Output; 2] = [Output::DP, Output::FD];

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

    /// The name of the exported function's (first) result.
    pub fn result_name(self) -> &'static str {
        self.row().results[0]
    }

    /// The names of the exported function's results, in order (one block of entries each).
    pub fn result_names(self) -> &'static [&'static str] {
        self.row().results
    }

    /// The output of a name, exactly as written (`h` and `H` are different outputs).
    pub fn parse(s: &str) -> Option<Output> {
        Output::ALL
            .into_iter()
            .chain(Output::CLOSURE)
            .chain(Output::IDENTIFICATION)
            .chain(Output::PARAMETERS)
            .chain(Output::FLOATING)
            .chain(Output::MOTION)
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

    pub fn uses_tau(self) -> bool {
        self.row().tau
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
