
/**
 * A model kept in WebAssembly memory: the robot, its calculating graph and every output's recursion, the
 * expressions developed so far and, after `reduce`, their reduced forms. Call `free()` when done with it
 * (a second `free()` does nothing; any other use of a freed model throws "model was freed").
 */
export class Model {
    static __wrap(ptr) {
        const obj = Object.create(Model.prototype);
        obj.__wbg_ptr = ptr;
        ModelFinalization.register(obj, obj.__wbg_ptr, obj);
        return obj;
    }
    __destroy_into_raw() {
        const ptr = this.__wbg_ptr;
        this.__wbg_ptr = 0;
        ModelFinalization.unregister(this);
        return ptr;
    }
    free() {
        const ptr = this.__destroy_into_raw();
        wasm.__wbg_model_free(ptr, 0);
    }
    /**
     * "floating base (free-flyer root)" or "fixed base".
     * @returns {string}
     */
    get baseModel() {
        let deferred1_0;
        let deferred1_1;
        try {
            const ret = wasm.model_baseModel(this.__wbg_ptr);
            deferred1_0 = ret[0];
            deferred1_1 = ret[1];
            return getStringFromWasm0(ret[0], ret[1]);
        } finally {
            wasm.__wbindgen_free(deferred1_0, deferred1_1, 1);
        }
    }
    /**
     * The base inertial parameters (identification): their number is the numerical rank of the regressor,
     * each a combination of standard parameters with its URDF value. The code of the regressor and base
     * regressor comes from `exportModel(model, target, { outputs: ["Y", "Yb"] })`.
     * @returns {BaseParameters}
     */
    baseParameters() {
        const ret = wasm.model_baseParameters(this.__wbg_ptr);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
    /**
     * Whether the model is written in base parameters (`generate` with `baseParams: true`).
     * @returns {boolean}
     */
    get baseParams() {
        const ret = wasm.model_baseParams(this.__wbg_ptr);
        return ret !== 0;
    }
    /**
     * The loops of a closed chain (null for a tree): loop joints, constraint rows kept and dropped, driven and
     * passive joints.
     * @returns {ClosureInfo | null}
     */
    closure() {
        const ret = wasm.model_closure(this.__wbg_ptr);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
    /**
     * The order of the configuration q `eval` takes: a floating base's base_x, base_y, base_z, base_qx,
     * base_qy, base_qz, base_qw, then the joints (dofNames otherwise).
     * @returns {string[]}
     */
    get configNames() {
        const ret = wasm.model_configNames(this.__wbg_ptr);
        var v1 = getArrayJsValueFromWasm0(ret[0], ret[1]);
        wasm.__wbindgen_free(ret[0], ret[1] * 4, 4);
        return v1;
    }
    /**
     * Develop (and, on a reduced model, reduce) one expression, with progress over the graph's nodes; its
     * `ExprInfo` afterwards. Already developed: returns at once.
     *
     * @throws {TypeError} when `name` is not a string or `onProgress` not a function.
     * @throws {RangeError} when `name` names no expression of the model.
     * @throws {Error} when the expression is over the size budget or the work limit (it is then recorded as not developed and its graph form stands in), or `onProgress` cancelled (its exception is rethrown).
     * @param {string} name - an expression name: P1, H12, C123, hG2 (H1_12 above 9 DOF)
     * @param {ProgressCallback} [onProgress] - progress reports; return false or throw to stop
     * @returns {ExprInfo}
     */
    develop(name, onProgress) {
        const ret = wasm.model_develop(this.__wbg_ptr, name, onProgress);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
    /**
     * The DOF in the model's order: moving, non-mimic joints depth-first, children in URDF order (Pinocchio's).
     * @returns {string[]}
     */
    get dofNames() {
        const ret = wasm.model_dofNames(this.__wbg_ptr);
        var v1 = getArrayJsValueFromWasm0(ret[0], ret[1]);
        wasm.__wbindgen_free(ret[0], ret[1] * 4, 4);
        return v1;
    }
    /**
     * tau, M (row-major), g, n, C (row-major) at a state, from the developed expressions when all are
     * developed, else from the calculating graph; `params` defaults to the URDF's values.
     *
     * @throws {TypeError} when a vector is not a Float64Array or an array of numbers.
     * @throws {RangeError} when a vector's length is not the DOF (parameters: `parameterNames().length`), an entry is not finite, or a floating base's quaternion is not of norm 1.
     * @param {Float64Array | number[]} q - joint positions, in dofNames order
     * @param {Float64Array | number[]} dq - joint velocities
     * @param {Float64Array | number[]} ddq - joint accelerations
     * @param {Float64Array | number[]} [params] - symbolic parameters (default parameterValues())
     * @returns {EvalResult}
     */
    eval(q, dq, ddq, params) {
        const ret = wasm.model_eval(this.__wbg_ptr, q, dq, ddq, params);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
    /**
     * Every expression of the model's default set (P, H, h_G, and C up to 12 DOF, or more once developed),
     * and those of the outputs named (`["dP"]`: the derivative entries dP1/dq2, dP1/ddq2), in the order P, H,
     * C, h_G, B, dP/dq, dP/dq', with its status: developed (with counts), not developed (with the reason) or
     * pending.
     *
     * @throws {TypeError} when `outputs` is not an array of strings.
     * @throws {RangeError} when an entry of `outputs` names no output.
     * @param {OutputName[]} [outputs] - outputs whose expressions are listed too, e.g. ["dP"] (default none)
     * @returns {ExprInfo[]}
     */
    expressions(outputs) {
        const ret = wasm.model_expressions(this.__wbg_ptr, outputs);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
    /**
     * The identifier the generated code is named after (`<fileStem>_inverse_dynamics`, `<fileStem>_dynamics.h`):
     * the page names downloads with it so file and function names agree.
     * @returns {string}
     */
    get fileStem() {
        let deferred1_0;
        let deferred1_1;
        try {
            const ret = wasm.model_fileStem(this.__wbg_ptr);
            deferred1_0 = ret[0];
            deferred1_1 = ret[1];
            return getStringFromWasm0(ret[0], ret[1]);
        } finally {
            wasm.__wbindgen_free(deferred1_0, deferred1_1, 1);
        }
    }
    /**
     * For a fixed base whose root link is not `world`: the note that says so and how to float it (else undefined).
     * @returns {string | undefined}
     */
    get floatingBaseNote() {
        const ret = wasm.model_floatingBaseNote(this.__wbg_ptr);
        let v1;
        if (ret[0] !== 0) {
            v1 = getStringFromWasm0(ret[0], ret[1]);
            wasm.__wbindgen_free(ret[0], ret[1] * 1, 1);
        }
        return v1;
    }
    /**
     * Whether the robot floats (a free-flyer root: `generate` with `floatingBase: true`, or the URDF's own
     * floating joint).
     * @returns {boolean}
     */
    get floatingBase() {
        const ret = wasm.model_floatingBase(this.__wbg_ptr);
        return ret !== 0;
    }
    /**
     * A calculating graph as named equations (KaTeX-ready): "newton_euler" (phase 1, the recursion of P) or
     * "reduced" (phase 4, the reduced expressions; a reduced model only).
     *
     * @throws {TypeError} when `which` is not a string.
     * @throws {RangeError} when `which` is not "newton_euler" or "reduced".
     * @throws {Error} when `which` is "reduced" and the model is not reduced.
     * @param {GraphForm} which - "newton_euler" or "reduced"
     * @returns {GraphEquation[]}
     */
    graphEquations(which) {
        const ret = wasm.model_graphEquations(this.__wbg_ptr, which);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
    /**
     * KaTeX-ready LaTeX of one developed expression (`H_{12} = …`; long sums in `\begin{aligned}`), in its
     * developed form or, on a reduced model, its reduced form.
     *
     * @throws {TypeError} when an argument is not a string.
     * @throws {RangeError} when `name` names no expression or `form` is not "developed" or "reduced".
     * @throws {Error} when the expression is not developed (call `develop(name)`), or `form` is "reduced" and the model is not reduced (call `reduce(model)` first).
     * @param {string} name - an expression name: P1, H12, C123, hG2
     * @param {ExpressionForm} form - "developed" or "reduced"
     * @returns {string}
     */
    latex(name, form) {
        let deferred2_0;
        let deferred2_1;
        try {
            const ret = wasm.model_latex(this.__wbg_ptr, name, form);
            var ptr1 = ret[0];
            var len1 = ret[1];
            if (ret[3]) {
                ptr1 = 0; len1 = 0;
                throw takeFromExternrefTable0(ret[2]);
            }
            deferred2_0 = ptr1;
            deferred2_1 = len1;
            return getStringFromWasm0(ptr1, len1);
        } finally {
            wasm.__wbindgen_free(deferred2_0, deferred2_1, 1);
        }
    }
    /**
     * Names of the symbolic parameters, XX1 … M1, XX2 … M_n, g (empty for a numeric model); in base
     * parameters, the base parameters (ZZ2R …) and g.
     * @returns {string[]}
     */
    parameterNames() {
        const ret = wasm.model_parameterNames(this.__wbg_ptr);
        var v1 = getArrayJsValueFromWasm0(ret[0], ret[1]);
        wasm.__wbindgen_free(ret[0], ret[1] * 4, 4);
        return v1;
    }
    /**
     * The URDF's values of `parameterNames()`, in that order (empty for a numeric model).
     * @returns {Float64Array}
     */
    parameterValues() {
        const ret = wasm.model_parameterValues(this.__wbg_ptr);
        return ret;
    }
    /**
     * Whether this model came from `reduce`.
     * @returns {boolean}
     */
    get reduced() {
        const ret = wasm.model_reduced(this.__wbg_ptr);
        return ret !== 0;
    }
    /**
     * The robot's name (the URDF's `<robot name>`).
     * @returns {string}
     */
    get robotName() {
        let deferred1_0;
        let deferred1_1;
        try {
            const ret = wasm.model_robotName(this.__wbg_ptr);
            deferred1_0 = ret[0];
            deferred1_1 = ret[1];
            return getStringFromWasm0(ret[0], ret[1]);
        } finally {
            wasm.__wbindgen_free(deferred1_0, deferred1_1, 1);
        }
    }
    /**
     * Statistics: counts per reduction phase, the Newton-Euler graph's cost, and per output the form this
     * model has with the counts of both forms (of a reduced model, the form export writes; an unreduced one's
     * export first develops h_G and H where their closed forms can compete, `export::prepared`).
     * @returns {Stats}
     */
    stats() {
        const ret = wasm.model_stats(this.__wbg_ptr);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
    /**
     * Whether inertial parameters and g are symbols (`generate` with `symbolic: true`).
     * @returns {boolean}
     */
    get symbolic() {
        const ret = wasm.model_symbolic(this.__wbg_ptr);
        return ret !== 0;
    }
    /**
     * How phase 3 reduced one expression: every identity application (the two addends compared, the
     * identity, the addends produced and those united with existing ones), with counts per identity. The
     * expression is developed first if needed.
     *
     * @throws {TypeError} when `name` is not a string.
     * @throws {Error} when no expression has that name or it is over its budget.
     * @param {string} name - an expression name such as H11
     * @returns {Trace}
     */
    trace(name) {
        const ret = wasm.model_trace(this.__wbg_ptr, name);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
    /**
     * The robot's links (with their visuals) and joints, for drawing.
     * @returns {RobotTree}
     */
    tree() {
        const ret = wasm.model_tree(this.__wbg_ptr);
        if (ret[2]) {
            throw takeFromExternrefTable0(ret[1]);
        }
        return takeFromExternrefTable0(ret[0]);
    }
}
if (Symbol.dispose) Model.prototype[Symbol.dispose] = Model.prototype.free;

/**
 * The robots shipped inside the module (`robots/`), the PUMA 560 first: id, display name and URDF text.
 * @returns {BundledRobot[]}
 */
export function bundledRobots() {
    const ret = wasm.bundledRobots();
    if (ret[2]) {
        throw takeFromExternrefTable0(ret[1]);
    }
    return takeFromExternrefTable0(ret[0]);
}

/**
 * The model as source text in a target language: code of the chosen form of each output (functions
 * `inverse_dynamics`, `inertia_matrix`, `gravity`, `coriolis`, `christoffel`, `nonlinear_effects`), or a
 * LaTeX document. (`export` is reserved in JavaScript.)
 *
 * @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
 * @throws {RangeError} when `target` or an output name is not one of the listed ones.
 * @throws {Error} when `model` was freed.
 * @param {Model} model - a model from generate or reduce
 * @param {Target} target - latex, c, c-header, rust, js, ts, python, numpy or matlab
 * @param {ExportOptions} [options] - outputs: the functions to emit (default all); baseParams: the code in base parameters
 * @returns {string}
 */
export function exportModel(model, target, options) {
    let deferred2_0;
    let deferred2_1;
    try {
        _assertClass(model, Model);
        const ret = wasm.exportModel(model.__wbg_ptr, target, options);
        var ptr1 = ret[0];
        var len1 = ret[1];
        if (ret[3]) {
            ptr1 = 0; len1 = 0;
            throw takeFromExternrefTable0(ret[2]);
        }
        deferred2_0 = ptr1;
        deferred2_1 = len1;
        return getStringFromWasm0(ptr1, len1);
    } finally {
        wasm.__wbindgen_free(deferred2_0, deferred2_1, 1);
    }
}

/**
 * URDF text -> model: the robot, its calculating graph and every output's recursion (no full development;
 * fast for any size). Develop and reduce expressions with `reduce` or `Model.develop`.
 *
 * @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
 * @throws {RangeError} when an option is out of range (`maxAddends` not an integer from 1 to 2e6, `gravity` not 3 finite numbers).
 * @throws {Error} when the URDF is not valid (the message names the link, joint, attribute or line), or `onProgress` cancelled (its exception is rethrown).
 * @param {string} urdfText - the URDF XML text
 * @param {GenerateOptions} [options] - symbolic, maxAddends, gravity, mimic, active, snapAngles, frames, internalParameters, baseParams, deadlineMs, grouping, floatingBase
 * @param {ProgressCallback} [onProgress] - progress reports; return false or throw to stop
 * @returns {Model}
 */
export function generate(urdfText, options, onProgress) {
    const ret = wasm.generate(urdfText, options, onProgress);
    if (ret[2]) {
        throw takeFromExternrefTable0(ret[1]);
    }
    return Model.__wrap(ret[0]);
}

/**
 * The base parameters identified from a recording by weighted least squares (as `symdyn identify`): each
 * estimate with its standard deviation, the condition number, the residual per joint; with
 * `options.validate` (a second recording) the torques predicted there and their RMS error.
 *
 * @throws {TypeError} when an argument has the wrong type, a column is missing, or `options` has an unknown key.
 * @throws {RangeError} when columns differ in length, are empty or hold a non-finite number.
 * @throws {Error} when the recording does not excite every base parameter, or has too few samples.
 * @param {Model} model - a model from generate (with its friction and armature options)
 * @param {RecordingColumns} data - columns q_<joint>, dq_<joint>, ddq_<joint>, tau_<joint> as Float64Arrays
 * @param {IdentifyOptions} [options] - validate: a second recording to predict
 * @returns {IdentifyResult}
 */
export function identify(model, data, options) {
    _assertClass(model, Model);
    const ret = wasm.identify(model.__wbg_ptr, data, options);
    if (ret[2]) {
        throw takeFromExternrefTable0(ret[1]);
    }
    return takeFromExternrefTable0(ret[0]);
}

/**
 * Develop (under the model's limits) and reduce: trigonometric identities and identical expressions
 * eliminated, the reduced calculating graph built, and per output the cheaper of closed form and recursion
 * chosen. Returns a new model; the input stays valid. An expression over its budget is recorded in
 * `expressions()` (status "not developed", with the reason) and its graph form stands in.
 *
 * @throws {TypeError} when an argument has the wrong type or `options` has an unknown key.
 * @throws {RangeError} when `options.develop` names no output or expression.
 * @throws {Error} when `model` was freed, or `onProgress` cancelled (its exception is rethrown).
 * @param {Model} model - a model from generate or reduce
 * @param {ReduceOptions} [options] - trig, develop
 * @param {ProgressCallback} [onProgress] - progress reports; return false or throw to stop
 * @returns {Model}
 */
export function reduce(model, options, onProgress) {
    _assertClass(model, Model);
    const ret = wasm.reduce(model.__wbg_ptr, options, onProgress);
    if (ret[2]) {
        throw takeFromExternrefTable0(ret[1]);
    }
    return Model.__wrap(ret[0]);
}

/**
 * The version of symdyn (the crate's), e.g. "0.1.0".
 * @returns {string}
 */
export function version() {
    let deferred1_0;
    let deferred1_1;
    try {
        const ret = wasm.version();
        deferred1_0 = ret[0];
        deferred1_1 = ret[1];
        return getStringFromWasm0(ret[0], ret[1]);
    } finally {
        wasm.__wbindgen_free(deferred1_0, deferred1_1, 1);
    }
}
function __wbg_get_imports() {
    const import0 = {
        __proto__: null,
        __wbg_Error_208446807d0d1e30: function(arg0, arg1) {
            const ret = Error(getStringFromWasm0(arg0, arg1));
            return ret;
        },
        __wbg_String_8564e559799eccda: function(arg0, arg1) {
            const ret = String(arg1);
            const ptr1 = passStringToWasm0(ret, wasm.__wbindgen_malloc, wasm.__wbindgen_realloc);
            const len1 = WASM_VECTOR_LEN;
            getDataViewMemory0().setInt32((arg0 >>> 0) + 4 * 1, len1, true);
            getDataViewMemory0().setInt32((arg0 >>> 0) + 4 * 0, ptr1, true);
        },
        __wbg___wbindgen_boolean_get_4f1baf9a00be3c74: function(arg0) {
            const v = arg0;
            const ret = typeof(v) === 'boolean' ? v : undefined;
            return isLikeNone(ret) ? 0xFFFFFF : ret ? 1 : 0;
        },
        __wbg___wbindgen_is_bigint_5fa10641e039d3ef: function(arg0) {
            const ret = typeof(arg0) === 'bigint';
            return ret;
        },
        __wbg___wbindgen_is_function_741ff2bb612836f5: function(arg0) {
            const ret = typeof(arg0) === 'function';
            return ret;
        },
        __wbg___wbindgen_is_null_c22311b1cc228e3a: function(arg0) {
            const ret = arg0 === null;
            return ret;
        },
        __wbg___wbindgen_is_object_8b968c3ab8e96595: function(arg0) {
            const val = arg0;
            const ret = typeof(val) === 'object' && val !== null;
            return ret;
        },
        __wbg___wbindgen_is_string_fc456fee5d3317de: function(arg0) {
            const ret = typeof(arg0) === 'string';
            return ret;
        },
        __wbg___wbindgen_is_symbol_f846131a047725ea: function(arg0) {
            const ret = typeof(arg0) === 'symbol';
            return ret;
        },
        __wbg___wbindgen_is_undefined_be5b34249ff1fc15: function(arg0) {
            const ret = arg0 === undefined;
            return ret;
        },
        __wbg___wbindgen_jsval_eq_38d7bfbe4cc84039: function(arg0, arg1) {
            const ret = arg0 === arg1;
            return ret;
        },
        __wbg___wbindgen_number_get_934b640d0889af78: function(arg0, arg1) {
            const obj = arg1;
            const ret = typeof(obj) === 'number' ? obj : undefined;
            getDataViewMemory0().setFloat64((arg0 >>> 0) + 8 * 1, isLikeNone(ret) ? 0 : ret, true);
            getDataViewMemory0().setInt32((arg0 >>> 0) + 4 * 0, !isLikeNone(ret), true);
        },
        __wbg___wbindgen_string_get_7ce8eee7fd327545: function(arg0, arg1) {
            const obj = arg1;
            const ret = typeof(obj) === 'string' ? obj : undefined;
            var ptr1 = isLikeNone(ret) ? 0 : passStringToWasm0(ret, wasm.__wbindgen_malloc, wasm.__wbindgen_realloc);
            var len1 = WASM_VECTOR_LEN;
            getDataViewMemory0().setInt32((arg0 >>> 0) + 4 * 1, len1, true);
            getDataViewMemory0().setInt32((arg0 >>> 0) + 4 * 0, ptr1, true);
        },
        __wbg___wbindgen_throw_4c88d8bf264fd984: function(arg0, arg1) {
            throw new Error(getStringFromWasm0(arg0, arg1));
        },
        __wbg_call_a410eb4b59ed5965: function() { return handleError(function (arg0, arg1, arg2) {
            const ret = arg0.call(arg1, arg2);
            return ret;
        }, arguments); },
        __wbg_error_757e9472f8410341: function(arg0, arg1) {
            let deferred0_0;
            let deferred0_1;
            try {
                deferred0_0 = arg0;
                deferred0_1 = arg1;
                console.error(getStringFromWasm0(arg0, arg1));
            } finally {
                wasm.__wbindgen_free(deferred0_0, deferred0_1, 1);
            }
        },
        __wbg_from_87fac50a01cdcd8d: function() { return handleError(function (arg0) {
            const ret = Float64Array.from(arg0);
            return ret;
        }, arguments); },
        __wbg_from_eac91875c8a5ffa4: function(arg0) {
            const ret = Array.from(arg0);
            return ret;
        },
        __wbg_from_fa3804734c8d28b0: function() { return handleError(function (arg0) {
            const ret = Array.from(arg0);
            return ret;
        }, arguments); },
        __wbg_getPrototypeOf_8fbf04523e13de29: function() { return handleError(function (arg0) {
            const ret = Reflect.getPrototypeOf(arg0);
            return ret;
        }, arguments); },
        __wbg_get_2080c49015e35254: function() { return handleError(function (arg0, arg1) {
            const ret = Reflect.get(arg0, arg1);
            return ret;
        }, arguments); },
        __wbg_get_d7176cfb76d71114: function(arg0, arg1) {
            const ret = arg0[arg1 >>> 0];
            return ret;
        },
        __wbg_get_unchecked_e6325ad374eff861: function(arg0, arg1) {
            const ret = arg0[arg1 >>> 0];
            return ret;
        },
        __wbg_isArray_ba61a3fe9889ea31: function() { return handleError(function (arg0) {
            const ret = Array.isArray(arg0);
            return ret;
        }, arguments); },
        __wbg_isView_7c4f5a7c257b3a84: function(arg0) {
            const ret = ArrayBuffer.isView(arg0);
            return ret;
        },
        __wbg_keys_0686379887034411: function() { return handleError(function (arg0) {
            const ret = Object.keys(arg0);
            return ret;
        }, arguments); },
        __wbg_length_5a8bb8abe1e54e15: function(arg0) {
            const ret = arg0.length;
            return ret;
        },
        __wbg_length_b03a0fabb109b1e9: function(arg0) {
            const ret = arg0.length;
            return ret;
        },
        __wbg_length_e83e819f48c774e4: function(arg0) {
            const ret = arg0.length;
            return ret;
        },
        __wbg_new_37eb45aaf5eeb820: function() {
            const ret = new Array();
            return ret;
        },
        __wbg_new_4416a2fe2fac9c65: function(arg0, arg1) {
            const ret = new TypeError(getStringFromWasm0(arg0, arg1));
            return ret;
        },
        __wbg_new_7075786089b89c5e: function() {
            const ret = new Map();
            return ret;
        },
        __wbg_new_787b9fb330d55d78: function(arg0, arg1) {
            const ret = new Error(getStringFromWasm0(arg0, arg1));
            return ret;
        },
        __wbg_new_8a1847cd91d0d7fb: function(arg0, arg1) {
            const ret = new RangeError(getStringFromWasm0(arg0, arg1));
            return ret;
        },
        __wbg_new_bb74001155cb8ca8: function() {
            const ret = new Error();
            return ret;
        },
        __wbg_new_cd4348290afae586: function() {
            const ret = new Object();
            return ret;
        },
        __wbg_new_from_slice_aaf85a9746711968: function(arg0, arg1) {
            const ret = new Float64Array(getArrayF64FromWasm0(arg0, arg1));
            return ret;
        },
        __wbg_new_with_length_07edd8a7019b8c30: function(arg0) {
            const ret = new Float64Array(arg0 >>> 0);
            return ret;
        },
        __wbg_now_463ac581d2fc7ea3: function() {
            const ret = Date.now();
            return ret;
        },
        __wbg_prototypesetcall_a366c038a3918afa: function(arg0, arg1, arg2) {
            Float64Array.prototype.set.call(getArrayF64FromWasm0(arg0, arg1), arg2);
        },
        __wbg_set_2793479888329cb6: function() { return handleError(function (arg0, arg1, arg2) {
            const ret = Reflect.set(arg0, arg1, arg2);
            return ret;
        }, arguments); },
        __wbg_set_8282f7e0d2d01336: function(arg0, arg1, arg2) {
            const ret = arg0.set(arg1, arg2);
            return ret;
        },
        __wbg_set_d2d33b52458e984a: function(arg0, arg1, arg2) {
            arg0[arg1 >>> 0] = arg2;
        },
        __wbg_set_e4b9a833d288759a: function(arg0, arg1, arg2) {
            arg0[arg1] = arg2;
        },
        __wbg_stack_575c4e0918581b9c: function(arg0, arg1) {
            const ret = arg1.stack;
            const ptr1 = passStringToWasm0(ret, wasm.__wbindgen_malloc, wasm.__wbindgen_realloc);
            const len1 = WASM_VECTOR_LEN;
            getDataViewMemory0().setInt32((arg0 >>> 0) + 4 * 1, len1, true);
            getDataViewMemory0().setInt32((arg0 >>> 0) + 4 * 0, ptr1, true);
        },
        __wbindgen_generic_0000000000000001: function(arg0) {
            // Cast intrinsic for `F64 -> Externref`.
            const ret = arg0;
            return ret;
        },
        __wbindgen_generic_0000000000000002: function(arg0) {
            // Cast intrinsic for `I64 -> Externref`.
            const ret = arg0;
            return ret;
        },
        __wbindgen_generic_0000000000000003: function(arg0, arg1) {
            // Cast intrinsic for `Ref(String) -> Externref`.
            const ret = getStringFromWasm0(arg0, arg1);
            return ret;
        },
        __wbindgen_generic_0000000000000004: function(arg0) {
            // Cast intrinsic for `U64 -> Externref`.
            const ret = BigInt.asUintN(64, arg0);
            return ret;
        },
        __wbindgen_init_externref_table: function() {
            const table = wasm.__wbindgen_externrefs;
            table.set(0, undefined);
            table.set(1024, undefined);
            table.set(1025, null);
            table.set(1026, true);
            table.set(1027, false);
        },
    };
    return {
        __proto__: null,
        "./symdyn_bg.js": import0,
    };
}

const ModelFinalization = (typeof FinalizationRegistry === 'undefined')
    ? { register: () => {}, unregister: () => {} }
    : new FinalizationRegistry(ptr => wasm.__wbg_model_free(ptr, 1));

function addToExternrefTable0(obj) {
    const idx = wasm.__externref_table_alloc();
    wasm.__wbindgen_externrefs.set(idx, obj);
    return idx;
}

function _assertClass(instance, klass) {
    if (!(instance instanceof klass)) {
        throw new Error(`expected instance of ${klass.name}`);
    }
}

function getArrayF64FromWasm0(ptr, len) {
    ptr = ptr >>> 0;
    return getFloat64ArrayMemory0().subarray(ptr / 8, ptr / 8 + len);
}

function getArrayJsValueFromWasm0(ptr, len) {
    ptr = ptr >>> 0;
    const mem = getDataViewMemory0();
    const result = [];
    for (let i = ptr; i < ptr + 4 * len; i += 4) {
        result.push(wasm.__wbindgen_externrefs.get(mem.getUint32(i, true)));
    }
    wasm.__externref_drop_slice(ptr, len);
    return result;
}

let cachedDataViewMemory0 = null;
function getDataViewMemory0() {
    if (cachedDataViewMemory0 === null || cachedDataViewMemory0.buffer.detached === true || (cachedDataViewMemory0.buffer.detached === undefined && cachedDataViewMemory0.buffer !== wasm.memory.buffer)) {
        cachedDataViewMemory0 = new DataView(wasm.memory.buffer);
    }
    return cachedDataViewMemory0;
}

let cachedFloat64ArrayMemory0 = null;
function getFloat64ArrayMemory0() {
    if (cachedFloat64ArrayMemory0 === null || cachedFloat64ArrayMemory0.byteLength === 0) {
        cachedFloat64ArrayMemory0 = new Float64Array(wasm.memory.buffer);
    }
    return cachedFloat64ArrayMemory0;
}

function getStringFromWasm0(ptr, len) {
    ptr = ptr >>> 0;
    return decodeText(getUint8ArrayMemory0().subarray(ptr, ptr + len));
}

let cachedUint8ArrayMemory0 = null;
function getUint8ArrayMemory0() {
    if (cachedUint8ArrayMemory0 === null || cachedUint8ArrayMemory0.byteLength === 0) {
        cachedUint8ArrayMemory0 = new Uint8Array(wasm.memory.buffer);
    }
    return cachedUint8ArrayMemory0;
}

function handleError(f, args) {
    try {
        return f.apply(this, args);
    } catch (e) {
        const idx = addToExternrefTable0(e);
        wasm.__wbindgen_exn_store(idx);
    }
}

function isLikeNone(x) {
    return x === undefined || x === null;
}

function passStringToWasm0(arg, malloc, realloc) {
    if (realloc === undefined) {
        const buf = cachedTextEncoder.encode(arg);
        const ptr = malloc(buf.length, 1) >>> 0;
        getUint8ArrayMemory0().subarray(ptr, ptr + buf.length).set(buf);
        WASM_VECTOR_LEN = buf.length;
        return ptr;
    }

    let len = arg.length;
    let ptr = malloc(len, 1) >>> 0;

    const mem = getUint8ArrayMemory0();

    let offset = 0;

    for (; offset < len; offset++) {
        const code = arg.charCodeAt(offset);
        if (code > 0x7F) break;
        mem[ptr + offset] = code;
    }
    if (offset !== len) {
        if (offset !== 0) {
            arg = arg.slice(offset);
        }
        ptr = realloc(ptr, len, len = offset + arg.length * 3, 1) >>> 0;
        const view = getUint8ArrayMemory0().subarray(ptr + offset, ptr + len);
        const ret = cachedTextEncoder.encodeInto(arg, view);

        offset += ret.written;
        ptr = realloc(ptr, len, offset, 1) >>> 0;
    }

    WASM_VECTOR_LEN = offset;
    return ptr;
}

function takeFromExternrefTable0(idx) {
    const value = wasm.__wbindgen_externrefs.get(idx);
    wasm.__externref_table_dealloc(idx);
    return value;
}

let cachedTextDecoder = new TextDecoder('utf-8', { ignoreBOM: true });
cachedTextDecoder.decode();
const MAX_SAFARI_DECODE_BYTES = 2146435072;
let numBytesDecoded = 0;
function decodeText(bytes) {
    numBytesDecoded += bytes.length;
    if (numBytesDecoded >= MAX_SAFARI_DECODE_BYTES) {
        cachedTextDecoder = new TextDecoder('utf-8', { ignoreBOM: true });
        cachedTextDecoder.decode();
        numBytesDecoded = bytes.length;
    }
    return cachedTextDecoder.decode(bytes);
}

const cachedTextEncoder = new TextEncoder();

if (!('encodeInto' in cachedTextEncoder)) {
    cachedTextEncoder.encodeInto = function (arg, view) {
        const buf = cachedTextEncoder.encode(arg);
        view.set(buf);
        return {
            read: arg.length,
            written: buf.length
        };
    };
}

let WASM_VECTOR_LEN = 0;

let wasmModule, wasmInstance, wasm;
function __wbg_finalize_init(instance, module) {
    wasmInstance = instance;
    wasm = instance.exports;
    wasmModule = module;
    cachedDataViewMemory0 = null;
    cachedFloat64ArrayMemory0 = null;
    cachedUint8ArrayMemory0 = null;
    wasm.__wbindgen_start();
    return wasm;
}

async function __wbg_load(module, imports) {
    if (typeof Response === 'function' && module instanceof Response) {
        if (!module.ok) {
            throw new Error(`failed to fetch Wasm: ${module.status} ${module.statusText} fetching '${module.url}'`);
        }

        if (typeof WebAssembly.instantiateStreaming === 'function') {
            try {
                return await WebAssembly.instantiateStreaming(module, imports);
            } catch (e) {
                const validResponse = expectedResponseType(module.type);

                if (validResponse && module.headers.get('Content-Type') !== 'application/wasm') {
                    console.warn("`WebAssembly.instantiateStreaming` failed because your server does not serve Wasm with `application/wasm` MIME type. Falling back to `WebAssembly.instantiate` which is slower. Original error:\n", e);

                } else { throw e; }
            }
        }

        const bytes = await module.arrayBuffer();
        return await WebAssembly.instantiate(bytes, imports);
    } else {
        const instance = await WebAssembly.instantiate(module, imports);

        if (instance instanceof WebAssembly.Instance) {
            return { instance, module };
        } else {
            return instance;
        }
    }

    function expectedResponseType(type) {
        switch (type) {
            case 'basic': case 'cors': case 'default': return true;
        }
        return false;
    }
}

function initSync(module) {
    if (wasm !== undefined) return wasm;


    if (module !== undefined) {
        if (Object.getPrototypeOf(module) === Object.prototype) {
            ({module} = module)
        } else {
            console.warn('using deprecated parameters for `initSync()`; pass a single object instead')
        }
    }

    const imports = __wbg_get_imports();
    if (!(module instanceof WebAssembly.Module)) {
        module = new WebAssembly.Module(module);
    }
    const instance = new WebAssembly.Instance(module, imports);
    return __wbg_finalize_init(instance, module);
}

let __wbg_init_promise;
async function __wbg_init(module_or_path) {
    if (wasm !== undefined) return wasm;
    if (__wbg_init_promise === undefined) {
        __wbg_init_promise = __wbg_init_once(module_or_path);
        __wbg_init_promise.catch(() => { __wbg_init_promise = undefined; });
    }
    return __wbg_init_promise;
}

async function __wbg_init_once(module_or_path) {

    if (module_or_path !== undefined) {
        if (Object.getPrototypeOf(module_or_path) === Object.prototype) {
            ({module_or_path} = module_or_path)
        } else {
            console.warn('using deprecated parameters for the initialization function; pass a single object instead')
        }
    }

    if (module_or_path === undefined) {
        module_or_path = new URL('symdyn_bg.wasm', import.meta.url);
    }
    const imports = __wbg_get_imports();

    if (typeof module_or_path === 'string' || (typeof Request === 'function' && module_or_path instanceof Request) || (typeof URL === 'function' && module_or_path instanceof URL)) {
        module_or_path = fetch(module_or_path);
    }

    const { instance, module } = await __wbg_load(await module_or_path, imports);

    return __wbg_finalize_init(instance, module);
}

export { initSync, __wbg_init as default };
