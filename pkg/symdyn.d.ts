/* tslint:disable */
/* eslint-disable */
// symdyn: patched by scripts/build-wasm.sh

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



/**
 * A model kept in WebAssembly memory: the robot, its calculating graph and every output's recursion, the
 * expressions developed so far and, after `reduce`, their reduced forms. Call `free()` when done with it
 * (a second `free()` does nothing; any other use of a freed model throws "model was freed").
 */
export class Model {
    private constructor();
    /** Release the model's WebAssembly memory; a second call does nothing; any other use afterwards throws "model was freed". */
    free(): void;
    /** The same as `free()`, for `using m = generate(...)` (where the runtime has `Symbol.dispose`). */
    [Symbol.dispose](): void;
    /**
     * The base inertial parameters (identification): their number is the numerical rank of the regressor,
     * each a combination of standard parameters with its URDF value. The code of the regressor and base
     * regressor comes from `exportModel(model, target, { outputs: ["Y", "Yb"] })`.
     */
    baseParameters(): BaseParameters;
    /**
     * The loops of a closed chain (null for a tree): loop joints, constraint rows kept and dropped, driven and
     * passive joints.
     */
    closure(): ClosureInfo | null;
    /**
     * Develop (and, on a reduced model, reduce) one expression, with progress over the graph's nodes; its
     * `ExprInfo` afterwards. Already developed: returns at once.
     *
     * @throws {TypeError} when `name` is not a string or `onProgress` not a function.
     * @throws {RangeError} when `name` names no expression of the model.
     * @throws {Error} when the expression is over the size budget or the work limit (it is then recorded as not developed and its graph form stands in), or `onProgress` cancelled (its exception is rethrown).
     * @param name - an expression name: P1, H12, C123, hG2 (H1_12 above 9 DOF)
     * @param onProgress - progress reports; return false or throw to stop
     */
    develop(name: string, onProgress?: ProgressCallback): ExprInfo;
    /**
     * tau, M (row-major), g, n, C (row-major) at a state, from the developed expressions when all are
     * developed, else from the calculating graph; `params` defaults to the URDF's values.
     *
     * @throws {TypeError} when a vector is not a Float64Array or an array of numbers.
     * @throws {RangeError} when a vector's length is not the DOF (parameters: `parameterNames().length`), an entry is not finite, or a floating base's quaternion is not of norm 1.
     * @param q - joint positions, in dofNames order
     * @param dq - joint velocities
     * @param ddq - joint accelerations
     * @param params - symbolic parameters (default parameterValues())
     */
    eval(q: Float64Array | number[], dq: Float64Array | number[], ddq: Float64Array | number[], params?: Float64Array | number[]): EvalResult;
    /**
     * Every expression of the model's default set (P, H, h_G, and C up to 12 DOF, or more once developed),
     * and those of the outputs named (`["dP"]`: the derivative entries dP1/dq2, dP1/ddq2), in the order P, H,
     * C, h_G, B, dP/dq, dP/dq', with its status: developed (with counts), not developed (with the reason) or
     * pending.
     *
     * @throws {TypeError} when `outputs` is not an array of strings.
     * @throws {RangeError} when an entry of `outputs` names no output.
     * @param outputs - outputs whose expressions are listed too, e.g. ["dP"] (default none)
     */
    expressions(outputs?: OutputName[]): ExprInfo[];
    /**
     * A calculating graph as named equations (KaTeX-ready): "newton_euler" (phase 1, the recursion of P) or
     * "reduced" (phase 4, the reduced expressions; a reduced model only).
     *
     * @throws {TypeError} when `which` is not a string.
     * @throws {RangeError} when `which` is not "newton_euler" or "reduced".
     * @throws {Error} when `which` is "reduced" and the model is not reduced.
     * @param which - "newton_euler" or "reduced"
     */
    graphEquations(which: GraphForm): GraphEquation[];
    /**
     * KaTeX-ready LaTeX of one developed expression (`H_{12} = …`; long sums in `\begin{aligned}`), in its
     * developed form or, on a reduced model, its reduced form.
     *
     * @throws {TypeError} when an argument is not a string.
     * @throws {RangeError} when `name` names no expression or `form` is not "developed" or "reduced".
     * @throws {Error} when the expression is not developed (call `develop(name)`), or `form` is "reduced" and the model is not reduced (call `reduce(model)` first).
     * @param name - an expression name: P1, H12, C123, hG2
     * @param form - "developed" or "reduced"
     */
    latex(name: string, form: ExpressionForm): string;
    /**
     * Names of the symbolic parameters, XX1 … M1, XX2 … M_n, g (empty for a numeric model); in base
     * parameters, the base parameters (ZZ2R …) and g.
     */
    parameterNames(): string[];
    /**
     * The URDF's values of `parameterNames()`, in that order (empty for a numeric model).
     */
    parameterValues(): Float64Array;
    /**
     * Statistics: counts per reduction phase, the Newton-Euler graph's cost, and per output the form this
     * model has with the counts of both forms (of a reduced model, the form export writes; an unreduced one's
     * export first develops h_G and H where their closed forms can compete, `export::prepared`).
     */
    stats(): Stats;
    /**
     * How phase 3 reduced one expression: every identity application (the two addends compared, the
     * identity, the addends produced and those united with existing ones), with counts per identity. The
     * expression is developed first if needed.
     *
     * @throws {TypeError} when `name` is not a string.
     * @throws {Error} when no expression has that name or it is over its budget.
     * @param name - an expression name such as H11
     */
    trace(name: string): Trace;
    /**
     * The robot's links (with their visuals) and joints, for drawing.
     */
    tree(): RobotTree;
    /**
     * "floating base (free-flyer root)" or "fixed base".
     */
    readonly baseModel: string;
    /**
     * Whether the model is written in base parameters (`generate` with `baseParams: true`).
     */
    readonly baseParams: boolean;
    /**
     * The order of the configuration q `eval` takes: a floating base's base_x, base_y, base_z, base_qx,
     * base_qy, base_qz, base_qw, then the joints (dofNames otherwise).
     */
    readonly configNames: string[];
    /**
     * The DOF in the model's order: moving, non-mimic joints depth-first, children in URDF order (Pinocchio's).
     */
    readonly dofNames: string[];
    /**
     * The identifier the generated code is named after (`<fileStem>_inverse_dynamics`, `<fileStem>_dynamics.h`):
     * the page names downloads with it so file and function names agree.
     */
    readonly fileStem: string;
    /**
     * For a fixed base whose root link is not `world`: the note that says so and how to float it (else undefined).
     */
    readonly floatingBaseNote: string | undefined;
    /**
     * Whether the robot floats (a free-flyer root: `generate` with `floatingBase: true`, or the URDF's own
     * floating joint).
     */
    readonly floatingBase: boolean;
    /**
     * Whether this model came from `reduce`.
     */
    readonly reduced: boolean;
    /**
     * The robot's name (the URDF's `<robot name>`).
     */
    readonly robotName: string;
    /**
     * Whether inertial parameters and g are symbols (`generate` with `symbolic: true`).
     */
    readonly symbolic: boolean;
}

/**
 * The robots shipped inside the module (`robots/`), the PUMA 560 first: id, display name and URDF text.
 */
export function bundledRobots(): BundledRobot[];

/**
 * The model as source text in a target language: code of the chosen form of each output (functions
 * `inverse_dynamics`, `inertia_matrix`, `gravity`, `coriolis`, `christoffel`, `nonlinear_effects`), or a
 * LaTeX document. (`export` is reserved in JavaScript.)
 *
 * @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
 * @throws {RangeError} when `target` or an output name is not one of the listed ones.
 * @throws {Error} when `model` was freed.
 * @param model - a model from generate or reduce
 * @param target - latex, c, c-header, rust, js, ts, python, numpy or matlab
 * @param options - outputs: the functions to emit (default all); baseParams: the code in base parameters
 */
export function exportModel(model: Model, target: Target, options?: ExportOptions): string;

/**
 * URDF text -> model: the robot, its calculating graph and every output's recursion (no full development;
 * fast for any size). Develop and reduce expressions with `reduce` or `Model.develop`.
 *
 * @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
 * @throws {RangeError} when an option is out of range (`maxAddends` not an integer from 1 to 2e6, `gravity` not 3 finite numbers).
 * @throws {Error} when the URDF is not valid (the message names the link, joint, attribute or line), or `onProgress` cancelled (its exception is rethrown).
 * @param urdfText - the URDF XML text
 * @param options - symbolic, maxAddends, gravity, mimic, active, snapAngles, frames, internalParameters, baseParams, deadlineMs, grouping, floatingBase
 * @param onProgress - progress reports; return false or throw to stop
 */
export function generate(urdfText: string, options?: GenerateOptions, onProgress?: ProgressCallback): Model;

/**
 * The base parameters identified from a recording by weighted least squares (as `symdyn identify`): each
 * estimate with its standard deviation, the condition number, the residual per joint; with
 * `options.validate` (a second recording) the torques predicted there and their RMS error.
 *
 * @throws {TypeError} when an argument has the wrong type, a column is missing, or `options` has an unknown key.
 * @throws {RangeError} when columns differ in length, are empty or hold a non-finite number.
 * @throws {Error} when the recording does not excite every base parameter, or has too few samples.
 * @param model - a model from generate (with its friction and armature options)
 * @param data - columns q_<joint>, dq_<joint>, ddq_<joint>, tau_<joint> as Float64Arrays
 * @param options - validate: a second recording to predict
 */
export function identify(model: Model, data: RecordingColumns, options?: IdentifyOptions): IdentifyResult;

/**
 * Develop (under the model's limits) and reduce: trigonometric identities and identical expressions
 * eliminated, the reduced calculating graph built, and per output the cheaper of closed form and recursion
 * chosen. Returns a new model; the input stays valid. An expression over its budget is recorded in
 * `expressions()` (status "not developed", with the reason) and its graph form stands in.
 *
 * @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
 * @throws {RangeError} when `options.develop` names no output or expression.
 * @throws {Error} when `model` was freed, or `onProgress` cancelled (its exception is rethrown).
 * @param model - a model from generate or reduce
 * @param options - trig, develop
 * @param onProgress - progress reports; return false or throw to stop
 */
export function reduce(model: Model, options?: ReduceOptions, onProgress?: ProgressCallback): Model;

/**
 * The version of symdyn (the crate's), e.g. "0.1.0".
 */
export function version(): string;

// Loading the module (appended to the generated symdyn.d.ts by scripts/build-wasm.sh, replacing wasm-bindgen's
// declarations of the same names: the package's init and initSync also work without an argument in Node).

// The web types where the environment's lib declares them (lib "dom" or "webworker", @types/node), structural
// stand-ins where it does not: these declarations compile with any lib, under skipLibCheck false too.
type GlobalInstance<K extends string> = typeof globalThis extends { [P in K]: { prototype: infer T } } ? T : never;
type WasmNamespace = typeof globalThis extends { WebAssembly: infer W } ? W : never;
type WasmInstance<K extends string, Fallback> = [WasmNamespace] extends [never]
    ? Fallback
    : WasmNamespace extends { [P in K]: { prototype: infer T } } ? T : Fallback;

/** A compiled module (`WebAssembly.Module`). */
export type WasmModule = WasmInstance<"Module", object>;

/** The instance's memory (`WebAssembly.Memory`). */
export type WasmMemory = WasmInstance<"Memory", { readonly buffer: ArrayBuffer; grow(delta: number): number }>;

/** What `init` loads from: the URL of symdyn_bg.wasm (a string, URL or Request), a Response, its bytes or a compiled module. */
export type InitInput = string | GlobalInstance<"URL"> | GlobalInstance<"Request"> | GlobalInstance<"Response"> | ArrayBuffer | ArrayBufferView | WasmModule;

/** What `initSync` loads from: the bytes of symdyn_bg.wasm or a compiled module. */
export type SyncInitInput = ArrayBuffer | ArrayBufferView | WasmModule;

/** The loaded instance's exports; `memory` is its WebAssembly.Memory (the rest is internal to the package). */
export interface InitOutput {
    readonly memory: WasmMemory;
    readonly [name: string]: unknown;
}

/**
 * Load the module synchronously. In Node, `import ... from 'symdyn'` has already done it and this returns the
 * loaded instance; with no argument in Node it reads symdyn_bg.wasm next to the package's entry.
 *
 * @throws {TypeError} when there is no argument outside Node.
 * @throws {WebAssembly.CompileError} when the bytes are not the module.
 * @param input - `{ module }`: the bytes of symdyn_bg.wasm or a compiled WebAssembly.Module
 */
export function initSync(input?: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * Load the module (browsers and bundlers: once, before any other call). With no argument it fetches
 * symdyn_bg.wasm next to the package's entry (in Node it reads the file); a bundler that renames the file
 * passes its URL as `{ module_or_path: url }`. Later calls return the loaded instance.
 *
 * @throws {Error} when the file cannot be fetched or is not the module.
 * @param input - `{ module_or_path }`: a URL, a Response, the bytes or a compiled WebAssembly.Module
 */
export default function init(
    input?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>,
): Promise<InitOutput>;

// `Model[Symbol.dispose]` with a lib that has no `Symbol.dispose` (before esnext.disposable); the same
// declaration as the lib's and @types/node's, so they merge.
declare global {
    interface SymbolConstructor {
        readonly dispose: unique symbol;
    }
}
