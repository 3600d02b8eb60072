//! The command line's grammar on clap's derive API: the subcommands, their flags and help, and the parsers of
//! flag values (so that a bad value is reported by clap, naming the flag, with a suggestion where it has one).

use crate::develop::Selection;
use crate::export::Target;
use crate::model::{Frames, Grouping};
use crate::reduce::Output;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

const ABOUT: &str = "Symbolic dynamic models of robots from URDF (Rackovic's method): the Newton-Euler calculating \
graph, fully developed expressions, trigonometric reduction, LaTeX and code.";

/// The bundled robots' names, from the bundled-robots module: "puma560, stanford, rx90, planar2r".
pub fn bundled_names() -> String {
    crate::robot::bundled::ROBOTS
        .iter()
        .map(|r| r.0)
        .collect::<Vec<_>>()
        .join(", ")
}

fn robot_help() -> String {
    format!("A URDF file or a bundled robot ({})", bundled_names())
}

fn after_help() -> String {
    format!(
        "ROBOT is a URDF file or the name of a bundled robot ({}). A closed chain is its spanning tree plus \
         <loop_joint> (or <drake:ball_constraint>) elements; its driven joints are those a <transmission> names, \
         or --active NAME,NAME (every command takes it).\n\n`symdyn COMMAND --help` lists a command's flags.",
        bundled_names()
    )
}

const DEVELOP_HELP: &str = "Which expressions are fully developed, each under --max-addends; the rest use the \
recursion: none, default (every expression up to 12 DOF, H and hG above), all, outputs (P,H,hG,n,C,h,B; dP: the \
derivative entries dP1/dq2, dP1/ddq2, from P_i), or expression names (H11,C123,dP1/dq2). Default: `default` for generate, stats and the LaTeX export; the code export \
develops h_G under a budget tied to its recursion's cost, so its closed form competes only where it can win";

#[derive(Parser, Debug)]
#[command(
    name = "symdyn",
    version,
    about = ABOUT,
    after_help = after_help(),
    args_override_self = true,
    subcommand_required = false
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Summarise the model: DOF and joints, loops, graph size and cost, each output's recursion, the addends
    /// of every developed expression and why the others are not
    #[command(after_help = after_help())]
    Generate {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        develop: DevelopArg,
    },
    /// Reduction table per phase (addends, mul, add, trig), closed vs recursive per output, addends before and
    /// after per expression
    #[command(after_help = after_help())]
    Stats {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        develop: DevelopArg,
        /// Print JSON (per expression `developed` or `not developed` with the reason, `not_requested`, ...)
        #[arg(long)]
        json: bool,
    },
    /// Evaluate tau, M, C, g and n at a state, as JSON (a closed chain adds active, the completed state, B,
    /// constraint_rows and sigma); with `tau` in the state instead of `ddq`, the forward dynamics' ddq
    #[command(after_help = after_help())]
    Eval {
        #[command(flatten)]
        model: ModelArgs,
        /// The state: `q`, `dq`, `ddq`, each an array in DOF order or an object keyed by joint name (missing
        /// entries are 0); `tau` instead of `ddq` gives `ddq` by the forward dynamics (a closed chain's tau is
        /// read at its driven joints)
        #[arg(long, value_name = "STATE.json")]
        state: PathBuf,
        /// Also the derivatives of P: dtau_dq and dtau_ddq (dP/dq and dP/dq', rows i, columns j: dP_i/dx_j;
        /// a closed chain's tree's, as tree_dtau_dq and tree_dtau_ddq)
        #[arg(long)]
        derivatives: bool,
        /// Which form evaluates: the graph, the fully developed expressions, or the reduced ones (a robot over
        /// 12 DOF, or one whose development exceeds the budget, falls back to the graph and says so)
        #[arg(long, value_enum, default_value_t = Source::Analytic)]
        from: Source,
    },
    /// Write the model as code or LaTeX (C with `-o x.c` also writes `x.h`)
    #[command(after_help = after_help())]
    Export {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        develop: DevelopArg,
        /// The target language
        #[arg(long, value_name = "LANG", default_value = "c", value_parser = lang_parser())]
        lang: Target,
        /// The functions to write, comma-separated: P,H,hG,n,C,h; closed chains B,phi,J,Pc; identification
        /// Y,Yb; theta, the parameters of --internal-parameters from the URDF frames'; motion dP (dP/dq and
        /// dP/dq'), FD (forward dynamics) (default: P,H,hG,n,C,h, a closed chain's B,phi,J,Pc, and theta where
        /// it exists)
        #[arg(long, value_name = "LIST", value_parser = outputs)]
        outputs: Option<OutputList>,
        /// Write to FILE instead of standard output
        #[arg(short = 'o', value_name = "FILE")]
        output: Option<PathBuf>,
    },
    /// How phase 3 reduced one expression, step by step: every identity application (the two addends compared,
    /// the identity, what it produced, what it united with) and the count of each identity
    #[command(after_help = after_help())]
    Trace {
        #[command(flatten)]
        model: ModelArgs,
        /// The expression's name (P1, H11, C123, hG2, dP1/dq2 = dP_1/dq_2, dP1/ddq2 = dP_1/dq'_2, ...)
        #[arg(value_name = "EXPRESSION")]
        expression: String,
        /// Print the trace as JSON (its steps, and the count of each identity)
        #[arg(long)]
        json: bool,
    },
    /// Identify the base parameters from a recording: weighted least squares (Gautier's weights), each
    /// estimate's standard deviation, the condition number and the residual per joint, as JSON
    #[command(after_help = IDENTIFY_HELP)]
    Identify {
        #[command(flatten)]
        model: ModelArgs,
        /// The training recording: CSV with a header naming q_<joint>, dq_<joint>, ddq_<joint> and
        /// tau_<joint> for every joint (any order, other columns ignored), one row per sample
        #[arg(long, value_name = "TRAIN.csv")]
        data: PathBuf,
        /// A second recording (same columns): the torques the estimates predict there and their RMS error
        #[arg(long, value_name = "TEST.csv")]
        validate: Option<PathBuf>,
        /// json (default) or text (a summary table)
        #[arg(long, value_enum, default_value_t = Format::Json)]
        format: Format,
    },
    /// An exciting trajectory: a finite Fourier series per joint, within position, velocity and acceleration
    /// bounds, that minimises the condition number of the base-parameter observation matrix; written as CSV
    /// (t, q_<joint>, dq_<joint>, ddq_<joint>), its coefficients with --coefficients
    #[command(after_help = after_help())]
    Excite {
        #[command(flatten)]
        model: ModelArgs,
        /// Harmonics per joint
        #[arg(long, value_name = "N", default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..=50))]
        harmonics: u32,
        /// The period of the base frequency, in seconds
        #[arg(long, value_name = "SECONDS", default_value_t = 10.0, value_parser = period)]
        period: f64,
        /// Bound the trajectory by the URDF's joint limits (position, velocity; acceleration where the
        /// defaults give it) where present, instead of the defaults (|q - q0| <= 1 rad or 0.2 m, |q'| <= 2,
        /// |q''| <= 5)
        #[arg(long)]
        limits: bool,
        /// Samples written over one period
        #[arg(long, value_name = "N", default_value_t = 1000, value_parser = clap::value_parser!(u32).range(2..=10_000_000))]
        samples: u32,
        /// Also write the coefficients (JSON: per joint q0, a_k, b_k of q = q0 + sum a_k/(w k) sin(w k t) -
        /// b_k/(w k) cos(w k t)) to FILE
        #[arg(long, value_name = "FILE")]
        coefficients: Option<PathBuf>,
    },
    /// Print a shell completion script (e.g. `symdyn completions bash > /etc/bash_completion.d/symdyn`)
    Completions {
        /// The shell
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
}

/// What every command takes: the robot and how its model is built.
#[derive(Args, Debug)]
pub struct ModelArgs {
    #[arg(value_name = "ROBOT", help = robot_help())]
    pub robot: String,
    /// Inertial parameters and g as symbols (otherwise the URDF's numbers)
    #[arg(long)]
    pub symbolic: bool,
    /// The model in base parameters (the identifiable combinations, ZZ2R = ZZ2 + ...; with --symbolic the
    /// code's parameters are those and g); stats also lists their definitions and values
    #[arg(long)]
    pub base_params: bool,
    /// A free 6-DOF joint at the root link (legged robots, humanoids; Pinocchio's free-flyer conventions: q
    /// starts with the base's position and quaternion x y z w, velocities with its twist in the base frame)
    #[arg(long)]
    pub floating_base: bool,
    /// Largest number of addends a developed expression (or intermediate) may reach [default: 500000]
    #[arg(long, value_name = "N")]
    pub max_addends: Option<usize>,
    /// Treat <mimic> joints as independent DOF (what Pinocchio does without its mimic option)
    #[arg(long)]
    pub no_mimic: bool,
    /// The driven joints of a closed chain, comma-separated (overrides the URDF's <transmission> elements)
    #[arg(long, value_name = "NAME,NAME")]
    pub active: Option<String>,
    /// Take rpy angles within TOL rad of a multiple of pi/2 as that multiple (URDFs write 1.5708)
    /// [default: 1e-9]
    #[arg(long, value_name = "TOL", value_parser = tolerance)]
    pub snap_angles: Option<f64>,
    /// The body frames of the recursion: auto (each output's cheaper of the two), internal (symdyn's, from
    /// the joint axes) or urdf (the URDF's link frames); joint-space results are the same in every one
    #[arg(long, value_name = "FRAMES", default_value = "auto", value_parser = frames_parser())]
    pub frames: Frames,
    /// In a symbolic model in internal frames, the parameters are the internal frames' (otherwise the URDF
    /// frames', moved by a constant linear map)
    #[arg(long)]
    pub internal_parameters: bool,
    /// Stop developing and reducing after SECONDS of wall-clock time: what is left is reported (expressions
    /// "not developed: deadline", reductions cut short) and their graph form stands in [default: none]
    #[arg(long, value_name = "SECONDS", value_parser = seconds)]
    pub deadline: Option<f64>,
    /// How the base parameters are found: rules (Gautier-Khalil's grouping rules in closed form on the
    /// internal frames, completed by the numerical rank where they leave combinations) or rank (the numerical
    /// rank of the regressor alone)
    #[arg(long, value_name = "HOW", default_value = "rules", value_parser = grouping_parser())]
    pub grouping: Grouping,
    /// Joint friction added to each DOF's force, comma-separated: any of viscous (Fv q'), coulomb
    /// (Fc sgn q'), offset (Fo), or none; numeric values from the URDF's <dynamics damping= friction=>
    /// (offset 0); symbolic parameters Fv<j>, Fc<j>, Fo<j> after g [default: none]
    #[arg(long, value_name = "TERMS", value_parser = friction)]
    pub friction: Option<FrictionList>,
    /// Motor (rotor) inertia Ia<j> q''_j added to each DOF's force (and to H's diagonal; numeric value 0)
    #[arg(long)]
    pub armature: bool,
}

/// `--friction viscous,coulomb`: the joint terms' friction kinds (a newtype, a single value).
#[derive(Clone, Debug)]
pub struct FrictionList(pub crate::robot::JointTerms);

fn friction(s: &str) -> Result<FrictionList, String> {
    if s.trim().is_empty() {
        return Err("no friction terms (give any of viscous, coulomb, offset, or none)".into());
    }
    let words: Vec<&str> = s.split(',').map(str::trim).collect();
    let mut t = crate::robot::JointTerms::default();
    t.set_friction(&words)?;
    Ok(FrictionList(t))
}

const IDENTIFY_HELP: &str = "Output JSON: base_parameters (name, value, std, relative_std), condition_number, \
residual_rms (per joint, in DOF order), joint_std, warnings (relative std above 10 %, condition number above 1e4), \
and with --validate: validation {tau_predicted (a row per test row, a value per joint), rms_error}. Friction and \
motor inertia join the base parameters with --friction viscous,coulomb,offset and --armature.";

/// `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    Json,
    Text,
}

fn period(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 && t <= 1e6 => Ok(t),
        _ => Err("not a period in seconds (a positive number, e.g. 10)".to_string()),
    }
}

/// `--develop WHAT`.
#[derive(Args, Debug)]
pub struct DevelopArg {
    #[arg(long, value_name = "WHAT", help = DEVELOP_HELP, value_parser = develop)]
    pub develop: Option<Selection>,
}

/// `--from`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Source {
    /// The Newton-Euler calculating graph
    Graph,
    /// The fully developed expressions
    Analytic,
    /// The reduced expressions
    Reduced,
}

/// `--outputs P,H`: one value, a list (a newtype, since clap reads `Vec` as a repeated flag).
#[derive(Clone, Debug)]
pub struct OutputList(pub Vec<Output>);

/// The targets by their names in `--help`, with the aliases `Target::parse` also takes.
const LANGS: &[(&str, &[&str])] = &[
    ("c", &[]),
    ("c-header", &["h"]),
    ("rust", &["rs"]),
    ("js", &["javascript"]),
    ("ts", &["typescript"]),
    ("python", &["py"]),
    ("numpy", &[]),
    ("matlab", &["octave", "m"]),
    ("latex", &["tex"]),
];

/// `--lang`: the names listed (for help, completions and suggestions), read by `Target::parse`.
fn lang_parser() -> impl TypedValueParser<Value = Target> {
    PossibleValuesParser::new(
        LANGS
            .iter()
            .map(|(name, aliases)| PossibleValue::new(*name).aliases(aliases.iter().copied())),
    )
    .try_map(|s| Target::parse(&s).ok_or_else(|| format!("unknown target \"{s}\"")))
}

/// `--frames`: the names listed (help, completions, suggestions), read by `Frames::parse`.
fn frames_parser() -> impl TypedValueParser<Value = Frames> {
    PossibleValuesParser::new(["auto", "internal", "urdf"])
        .try_map(|s| Frames::parse(&s).ok_or_else(|| format!("unknown frames \"{s}\"")))
}

/// `--grouping`: read by `Grouping::parse`.
fn grouping_parser() -> impl TypedValueParser<Value = Grouping> {
    PossibleValuesParser::new(["rules", "rank"])
        .try_map(|s| Grouping::parse(&s).ok_or_else(|| format!("unknown grouping \"{s}\"")))
}

fn outputs(s: &str) -> Result<OutputList, String> {
    s.split(',')
        .map(str::trim)
        .map(|s| {
            if s.is_empty() {
                return Err("an empty output name (a list's entries are separated by single commas)".into());
            }
            Output::parse(s).ok_or_else(|| {
                format!("unknown output \"{s}\" (P, H, hG, n, C, h, B, phi, J, Pc, Y, Yb, theta, dP, FD)")
            })
        })
        .collect::<Result<_, _>>()
        .map(OutputList)
}

fn tolerance(s: &str) -> Result<f64, String> {
    s.parse()
        .map_err(|_| "not a number (a tolerance in rad, e.g. 1e-4)".to_string())
}

/// `--deadline SECONDS`: a finite non-negative number of seconds, to the millisecond.
fn seconds(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(t) if t.is_finite() && (0.0..=1e9).contains(&t) => Ok(t),
        _ => Err("not a number of seconds from 0 to 1e9 (e.g. 2.5)".to_string()),
    }
}

/// `--develop WHAT`: a keyword, a list of outputs, or a list of expression names.
fn develop(v: &str) -> Result<Selection, String> {
    Ok(match v {
        "none" => Selection::None,
        "default" => Selection::Default,
        "all" => Selection::All,
        list => {
            let items: Vec<&str> = list
                .split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .collect();
            if items.is_empty() {
                return Err("empty list".into());
            }
            match items
                .iter()
                .map(|s| Output::parse(s))
                .collect::<Option<Vec<_>>>()
            {
                Some(outs) => Selection::Outputs(outs),
                None => Selection::Names(items.iter().map(|s| s.to_string()).collect()),
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_grammar_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn every_listed_language_is_a_target_and_every_target_is_listed() {
        let mut seen = Vec::new();
        for (name, aliases) in LANGS {
            let t = Target::parse(name).unwrap_or_else(|| panic!("{name} is no target"));
            for a in *aliases {
                assert_eq!(Target::parse(a), Some(t), "alias {a} of {name}");
            }
            seen.push(t);
        }
        for t in Target::ALL {
            assert!(seen.contains(&t), "{t:?} has no name in LANGS");
        }
    }

    #[test]
    fn every_listed_frames_name_parses() {
        for name in ["auto", "internal", "urdf"] {
            assert!(Frames::parse(name).is_some(), "{name}");
        }
    }
}
