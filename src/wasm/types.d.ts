
/** Options of `generate`; every key is optional, an unknown key is a `TypeError`. */
export interface GenerateOptions {
  /** The 10 inertial parameters of each moving body and g as symbols (default false: the URDF's numbers). */
  symbolic?: boolean;
  /** Most addends one developed expression (or intermediate) may reach, an integer from 1 to 2e6 (default 500000; a development may need about 1 KB per addend of its budget, and WebAssembly has 4 GB); it also sets the work limits of development. */
  maxAddends?: number;
  /** Gravity in the root frame (default [0, 0, -9.81]). */
  gravity?: [number, number, number] | Float64Array;
  /** Honour `<mimic>` joints (default true); false makes them independent DOF. */
  mimic?: boolean;
  /** The driven joints of a closed chain, by name (overrides the URDF's `<transmission>` elements). */
  active?: string[];
  /** rpy angles within this many rad of a multiple of pi/2 are taken as that multiple (default 1e-9; 0 to 0.1). */
  snapAngles?: number;
  /** Body frames of the model: "auto" (default: each output in the cheaper of symdyn's internal frames and the URDF's), "internal" or "urdf"; joint-space results are the same in all. */
  frames?: "auto" | "internal" | "urdf";
  /** In a symbolic model in internal frames, the parameters are the internal frames' (default false: the URDF frames'). */
  internalParameters?: boolean;
  /** Wall-clock milliseconds each call on this model (generate's developments, reduce, developExpression) may spend developing and reducing, an integer from 0 to 1e12 (default: no deadline). What it stops is reported: expressions with status "not developed" and reason "deadline", reductions cut short in `Stats.reductionLimited`. */
  deadlineMs?: number;
  /** The model in base parameters (default false): with `symbolic`, its parameters are the base parameters (`ZZ2R` ...; `Model.baseParameters()` defines them) and g; numeric, the same torques from fewer operations. */
  baseParams?: boolean;
  /** How the base parameters are found: "rules" (default: Gautier-Khalil's grouping rules in closed form on the internal frames, completed by the numerical rank where they leave combinations) or "rank" (the numerical rank of the regressor alone). */
  grouping?: "rules" | "rank";
  /** A free 6-DOF joint at the root link (default false; a URDF's own floating joint floats the robot either way), in Pinocchio's free-flyer conventions: `eval`'s q is the base's position and unit quaternion x y z w, then the joints (`Model.configNames`); velocities, accelerations and results start with the base's twist (linear, angular) and wrench (force, moment) in the base frame (`dofNames` base_vx ... base_wz). */
  floatingBase?: boolean;
  /** Joint friction added to each DOF's force: any of "viscous" (Fv q'), "coulomb" (Fc sgn q'), "offset" (Fo), or ["none"] (default: none). Values from the URDF's `<dynamics damping= friction=>`; symbolic parameters `Fv<j>`, `Fc<j>`, `Fo<j>` after g. */
  friction?: ("viscous" | "coulomb" | "offset" | "none")[];
  /** Motor (rotor) inertia `Ia<j>` q''_j added to each DOF's force and to H's diagonal (default false; numeric value 0). */
  armature?: boolean;
}
/** A recording for `identify`: per DOF the columns `q_<joint>`, `dq_<joint>`, `ddq_<joint>`, `tau_<joint>`, each one entry per sample; other keys are ignored. */
export type RecordingColumns = { [column: string]: Float64Array | number[] };
/** Options of `identify`; an unknown key is a `TypeError`. */
export interface IdentifyOptions {
  /** A second recording: the torques the estimates predict there, and their RMS error per joint. */
  validate?: RecordingColumns;
}
/** One estimated base parameter. */
export interface EstimatedParameter {
  name: string;
  value: number;
  /** Standard deviation of the estimate. */
  std: number;
  /** 100 std / |value| (%); null when the value is 0. */
  relativeStd: number | null;
}
/** The result of `identify` (the JSON of `symdyn identify`, in camelCase). */
export interface IdentifyResult {
  /** DOF names: the order of every per-joint list. */
  joints: string[];
  samples: number;
  baseParameters: EstimatedParameter[];
  /** Of the observation matrix: largest over smallest singular value. */
  conditionNumber: number;
  /** RMS of the weighted fit's residual, per joint. */
  residualRms: Float64Array;
  /** Gautier's weights: each joint's residual standard deviation in the ordinary fit. */
  jointStd: Float64Array;
  /** Poorly excited parameters (relative std above 10 %) and a condition number above 1e4. */
  warnings: string[];
  /** With `options.validate`: the predicted torques, flat and row-major (a row per sample, a column per joint: [k*joints.length + j]), and the RMS error per joint. */
  validation: { tauPredicted: Float64Array; rmsError: Float64Array } | null;
}
/** Which expressions `reduce` develops first: none, the default set (P, H, h_G, and C up to 12 DOF), all (the C tensor included), or a list of output names or of expression names. */
export type DevelopSelection = "none" | "default" | "all" | OutputName[] | string[];
/** Options of `reduce`; every key is optional, an unknown key is a `TypeError`. */
export interface ReduceOptions {
  /** Eliminate trigonometric identities (default true). */
  trig?: boolean;
  /** What to develop before reducing (default "default"). */
  develop?: DevelopSelection;
}
/** The output functions of generated code: P (inverse dynamics), H (inertia matrix), hG (gravity), n (Coriolis/centrifugal vector C q'), C (Christoffel matrix), h (nonlinear effects n + hG); closed chains also B (matrix of chain closure, -J^T), phi (closure residual), J (constraint Jacobian), Pc (closed-chain inverse dynamics: P and sigma); identification Y (regressor, P = Y theta), Yb (base regressor), exported when asked for; a symbolic model in internal parameters also theta (its parameters from the URDF frames', exported with it); a numeric floating base also Ag (the centroidal momentum matrix, exported with it). */
export type OutputName = "P" | "H" | "hG" | "n" | "C" | "h" | "B" | "phi" | "J" | "Pc" | "Y" | "Yb" | "theta" | "Ag" | "dP" | "FD";
/** Options of `exportModel`; an unknown key is a `TypeError`. */
export interface ExportOptions {
  /** The functions to emit (default all; at least one). */
  outputs?: OutputName[];
  /** Write the code in base parameters, as for a model generated with `baseParams` (default false: the model's own parameters). */
  baseParams?: boolean;
}
/** The languages `exportModel` writes. */
export type Target = "latex" | "c" | "c-header" | "rust" | "js" | "ts" | "python" | "numpy" | "matlab";
/** Which form of an expression `Model.latex` writes. */
export type ExpressionForm = "developed" | "reduced";
/** Which calculating graph `Model.graphEquations` lists: phase 1 (Newton-Euler) or phase 4 (the reduced expressions). */
export type GraphForm = "newton_euler" | "reduced";
/** The kinds of model expressions: P_i, H_ij, C_ijk (coefficient of q'_j q'_k in P_i), h_G,i, a closed chain's B_ir, and the derivative entries dP_i/dq_j ("dPdq", named dP1/dq2) and dP_i/dq'_j ("dPddq", named dP1/ddq2). */
export type ExprKind = "P" | "H" | "C" | "hG" | "B" | "dPdq" | "dPddq";
/** One progress report: `done` of `total` units of the step `phase`. */
export interface Progress {
  /** The step: "recursive forms", an expression name while developing, "trig", "graph", or a phase of one development. */
  phase: string;
  /** Units of the step done so far. */
  done: number;
  /** Units of the step in all. */
  total: number;
}
/** Called with each progress report; returning `false` or throwing stops the work (the call then throws: the callback's exception, or an `Error` saying it was cancelled). */
export type ProgressCallback = (p: Progress) => boolean | void;
/** Operation counts of an expression or phase. */
export interface Counts {
  /** Addends of the sum. */
  addends: number;
  /** Multiplications (x^k costs k-1; factors of ±1 free). */
  mul: number;
  /** Additions and subtractions. */
  add: number;
  /** sin and cos evaluations. */
  trig: number;
}
/** Operation counts of a function. */
export interface OpCounts { mul: number; add: number; trig: number }
/** Numbers taken as exact by a tolerance (src/numeric.rs), by tolerance; exact zeros and equalities are not counted (`symdyn stats --json` writes frames_snapped, frames_rounded). */
export interface Approximations {
  /** Addends whose coefficient was non-zero rounding residue after like addends were united, dropped (CANCEL_TOL). */
  cancelled: number;
  /** Identity applications that took unequal coefficients as equal or opposite, and negligible split parts dropped (COEF_EQ_TOL). */
  equated: number;
  /** Compound-angle coefficients and offsets moved onto the grid (ANGLE_GRID). */
  gridded: number;
  /** Non-zero constants written into a calculating graph as 0, each time (ROUND_ZERO). */
  rounded: number;
  /** Angles taken as a multiple of pi/2 that are not one in f64 (--snap-angles / snapAngles, RIGHT_ANGLE_TOL). */
  snapped: number;
  /** Internal frames: near-parallel axes taken as parallel, near-zero normals as zero, rotation entries and positions within FRAME_ROUND of 0 or ±1 as those (FRAME_LINE_TOL, FRAME_ROUND). */
  framesSnapped: number;
  /** Internal frames: numbers changed by rounding to FRAME_DIGITS = 12 significant digits. */
  framesRounded: number;
}
/** Why an expression has no developed form: over the size budget, the work limit, a variable's degree, the model's total bound, the deadline (`deadlineMs`), cancelled, or another error. */
export type NotDevelopedReason = "budget" | "work" | "degree" | "bound" | "deadline" | "cancelled" | "error";
/** One expression of the model and its state. */
export interface ExprInfo {
  /** P1, H12, C123, hG2 (with more than 9 DOF the indices are separated: H1_12); dP1/dq2 and dP1/ddq2 (dP_1/dq'_2) for the derivative entries. */
  name: string;
  kind: ExprKind;
  /** The name as LaTeX: H_{12}, h_{G,2} (separated where `name` is: H_{1,12}); \frac{\partial P_{1}}{\partial q_{2}}. */
  latexName: string;
  /** developed (counts present), not developed (reason and message present) or pending (not tried yet). */
  status: "developed" | "not developed" | "pending";
  /** Counts of the fully developed form, when developed. */
  developed?: Counts;
  /** Counts after reduction, when developed and the model is reduced. */
  reduced?: Counts;
  reason?: NotDevelopedReason;
  /** The error that stopped its development. */
  message?: string;
}
/** Statistics of a model: the reduction phases, the Newton-Euler graph and each output's form in this model (of a reduced model, the form export writes; an unreduced model's export first develops h_G and H where their closed forms can compete). */
export interface Stats {
  /** Totals over the developed expressions per phase: fully developed; after reduce also trig identities, identical expressions, the reduced graph. */
  phases: { phase: "developed" | "trig" | "identical" | "graph"; label: string; counts: Counts }[];
  /** The Newton-Euler calculating graph of P (phase 1): operation nodes and their cost. */
  newtonEuler: { nodes: number; mul: number; add: number; trig: number };
  /** Per output function, the form export emits and the cost of both forms (closed only where its expressions are developed); "mixed": some entries from the closed form, the others from the recursion, at the cost `mixed`; inBaseParameters: the recursion is the model's in base parameters (a symbolic model computes them from its parameters first; the same function, fewer operations). */
  chosen: { output: OutputName; form: "closed" | "recursive" | "mixed"; closed?: OpCounts; recursive?: OpCounts; mixed?: OpCounts; inBaseParameters: boolean }[];
  /** Addends that cancelled while developing (each once, where it cancelled). */
  droppedAddends: number;
  /** Numbers taken as exact by a tolerance (the fields of `symdyn stats --json`'s approximations, camelCase). */
  approximations: Approximations;
  /** Trigonometric identities applied by reduce. */
  identities: number;
  /** Expressions equal (up to a constant factor) to an earlier one. */
  identicalExpressions: number;
  /** Expressions whose identities a limit stopped short of their fixed point (still exact, less reduced): "rounds", "angles" (the angle table is full) or "deadline". */
  reductionLimited: { name: string; limit: "rounds" | "angles" | "deadline" }[];
}
/** The model's quantities at one state: tau = M ddq + n + g, n = C dq; matrices row-major n*n. A closed chain's also has every field of `ClosedEval` (a tree's has none of them). */
export interface EvalResult extends Partial<ClosedEval> {
  /** The generalized forces P (inverse dynamics). */
  tau: Float64Array;
  /** The inertia matrix H, row-major n*n. */
  M: Float64Array;
  /** The gravity vector h_G. */
  g: Float64Array;
  /** The Coriolis/centrifugal vector n = C dq. */
  n: Float64Array;
  /** The Christoffel matrix C, row-major n*n. */
  C: Float64Array;
  /** A numeric floating base: the centroidal momentum matrix A_G, row-major 6 x n (linear then angular momentum about the centre of mass, world axes). */
  Ag?: Float64Array;
  /** The scale of each tau: the recursion in absolute values, sines and cosines taken as 1 (for a closed chain plus |B sigma|); |tau| at most 1e-11 of it is rounding of an exact zero. */
  tauScale: Float64Array;
  /** The same scale for g. */
  gScale: Float64Array;
}
/** A closed chain at a completed state (`Model.eval` of a model with loops adds these to EvalResult: `if (r.sigma)`). */
export interface ClosedEval {
  /** Driven joints, in DOF order. */
  active: string[];
  /** The completed state: passive q closed by Newton, passive dq and ddq from the constraints. */
  q: Float64Array; dq: Float64Array; ddq: Float64Array;
  /** The tree's inverse dynamics at that state (tau is the closed chain's P, zero at passive joints). */
  treeTau: Float64Array;
  /** B = -J^T, row-major DOF x constraint rows. */
  B: Float64Array;
  /** Constraint row names (loop.x, loop.u, loop.rx, ...). */
  constraintRows: string[];
  /** Reactions of chain closure. */
  sigma: Float64Array;
  /** Largest closure residual at the completed state. */
  residual: number;
}
/** The loops of a closed chain. */
export interface ClosureInfo {
  loops: { name: string; kind: "spherical" | "revolute" | "fixed"; link1: string; link2: string }[];
  rows: string[];
  /** Rows dropped as identically zero (planar loops). */
  dropped: string[];
  active: string[];
  passive: string[];
}
/** How phase 3 reduced one expression, step by step (addends as KaTeX-ready LaTeX). */
export interface Trace {
  name: string;
  steps: { identity: string; compared: [string, string]; also: string[]; produced: string[]; united: string[] }[];
  counts: { [identity: string]: number };
  /** Addends of the fully developed expression. */
  developedAddends: number;
  /** Addends after phase 3. */
  reducedAddends: number;
  truncated: boolean;
  identities: number;
}
/** The base inertial parameters: combinations of the standard ones (10 per moving body) that P depends on. */
export interface BaseParameters {
  /** Numerical rank of the regressor stacked over 200 random states = the number of base parameters. */
  rank: number;
  /** Standard parameters, in order (XX1 ... M1, XX2 ...). */
  standard: string[];
  unidentifiable: string[];
  /** `ZZ2R = ZZ2 + 0.186451 M3 + ...`, with their terms and their values from the URDF; `source`: from the closed-form rules alone, or completed (or found) by the numerical rank. */
  base: { name: string; text: string; terms: [string, number][]; value: number; source: "rules" | "rank" }[];
  /** How they were found (the model's `grouping` option; the rules fall back to the rank where they do not apply). */
  grouping: "rules" | "rank";
}
/** One named equation of a calculating graph. */
export interface GraphEquation { name: string; latex: string }
/** The geometry of the robot, for drawing. */
export interface RobotTree {
  links: { name: string; visuals: { kind: "box" | "cylinder" | "sphere" | "mesh"; size: Float64Array; xyz: Float64Array; rpy: Float64Array }[];
           /** The mass of the link's `<inertial>` (kg) and its centre of mass in the link's frame (m). */ mass: number; com: Float64Array }[];
  joints: { name: string; /** "floating": the URDF's own free joint at the root. */ kind: "revolute" | "continuous" | "prismatic" | "fixed" | "floating"; parent: string; child: string;
            xyz: Float64Array; rpy: Float64Array; axis: Float64Array; /** Its DOF index; null for a fixed joint and a mimic joint. */ dof: number | null;
            /** A mimic joint's drive: its position is multiplier * (the position of `joint`) + offset; null otherwise. */
            mimic: { joint: string; multiplier: number; offset: number } | null }[];
}
/** A robot shipped inside the module. */
export interface BundledRobot { id: string; name: string; urdf: string }
