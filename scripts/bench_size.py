#!/usr/bin/env python3
"""Helper of scripts/bench_size.sh (not meant to be run alone).

  bench_size.py pin NAME URDF N      Pinocchio: N timed runs (after one warm-up) of
                                     pinocchio.buildModelFromUrdf(URDF) + model.createData() in this process;
                                     prints one JSON line {robot, kind: "pin", nv, ms: [...], median_ms}.
                                     Needs the venv python of scripts/pyenv.sh (pin 4.1.0).
  bench_size.py table RESULTS.jsonl  the markdown table (and notes) from the JSON lines the other steps wrote.
"""
import json
import statistics
import sys
import time

# Targets of issue 9 ("Measure"): native URDF text -> C source, and the page from upload to summary-with-downloads.
ARMS = {"planar2r", "puma560", "ur5", "panda_arm", "iiwa"}  # arms up to 7 DOF: native <= 20 ms
NATIVE_TARGET_MS = {**{r: 20 for r in ARMS}, "g1": 100, "tiago_dual": 500}
PAGE_TARGET_MS = {"panda_arm": 500, "g1": 1000}


def pin_main(name, urdf, n):
    import pinocchio as pin

    n = int(n)
    model = pin.buildModelFromUrdf(urdf)  # warm-up (file cache, first-call costs)
    model.createData()
    ms = []
    for _ in range(n):
        t0 = time.perf_counter_ns()
        model = pin.buildModelFromUrdf(urdf)
        model.createData()
        ms.append((time.perf_counter_ns() - t0) / 1e6)
    print(json.dumps({"robot": name, "kind": "pin", "nv": model.nv, "nq": model.nq, "ms": ms,
                      "median_ms": statistics.median(ms), "version": pin.__version__}))


def fmt_ms(x):
    if x is None:
        return "—"
    if x >= 100:
        return f"{x:.0f}"
    if x >= 10:
        return f"{x:.1f}"
    return f"{x:.2f}"


def fmt_mb(b):
    return "—" if b is None else f"{b / 1048576:.1f}"


def target_cell(value, target, strict=False):
    """'≤ 20 ✓' / '≤ 20 ✗' (strict: '<')."""
    if target is None:
        return "—"
    sign = "<" if strict else "≤"
    if value is None:
        return f"{sign} {target} ?"
    ok = value < target if strict else value <= target
    return f"{sign} {target} {'✓' if ok else '✗'}"


def page_cell(page):
    """median, and the first upload of that robot when there were several: '221 (1st 340)'."""
    if not page:
        return "—"
    if not page.get("ok"):
        return page.get("status", "failed")
    cell = fmt_ms(page["median_ms"])
    if page.get("runs", 1) > 1:
        cell += f" (1st {fmt_ms(page.get('first_ms'))})"
    return cell


def ratio(a, b):
    if a is None or b is None or b <= 0:
        return "—"
    return f"{a / b:.0f}×" if a / b >= 10 else f"{a / b:.1f}×"


def table_main(path):
    rows = {}
    order = []
    meta = {}
    for line in open(path, encoding="utf-8"):
        line = line.strip()
        if not line:
            continue
        d = json.loads(line)
        if d.get("kind") == "meta":
            meta.update(d)
            continue
        r = d["robot"]
        if r not in rows:
            rows[r] = {}
            order.append(r)
        rows[r][d["kind"]] = d

    notes = []
    out = []
    head = ["robot", "DOF", "native ms", "target", "peak RSS MB", "wasm ms", "wasm 1st ms", "wasm mem MB",
            "page summary ms", "page downloads ms", "page target", "Pinocchio ms", "native / Pin", "wasm / Pin", "page / Pin"]
    out.append("| " + " | ".join(head) + " |")
    out.append("|" + "|".join("---" for _ in head) + "|")
    for r in order:
        d = rows[r]
        nat, pin, wasm, page = d.get("native"), d.get("pin"), d.get("wasm"), d.get("page")
        dof = nat.get("dof") if nat else None
        nat_ms = nat.get("median_ms") if nat and nat.get("ok") else None
        pin_ms = pin.get("median_ms") if pin else None
        wasm_ms = wasm.get("median_ms") if wasm and wasm.get("ok") else None
        page_ms = page.get("median_ms") if page and page.get("ok") else None
        cells = [
            r,
            str(dof) if dof is not None else "—",
            fmt_ms(nat_ms) if nat_ms is not None else ("failed" if nat else "—"),
            target_cell(nat_ms, NATIVE_TARGET_MS.get(r)),
            fmt_mb(nat.get("peak_kb") * 1024) if nat and nat.get("peak_kb") is not None else "—",
            fmt_ms(wasm_ms) if wasm_ms is not None else ("failed" if wasm else "—"),
            fmt_ms(wasm.get("first_ms")) if wasm and wasm.get("ok") else "—",
            fmt_mb(wasm.get("memory_bytes")) if wasm and wasm.get("memory_bytes") is not None else "—",
            fmt_ms(page.get("summary_median_ms")) if page and page.get("ok") else "—",
            page_cell(page),
            target_cell(page_ms, PAGE_TARGET_MS.get(r), strict=True),
            fmt_ms(pin_ms) if pin_ms is not None else "—",
            ratio(nat_ms, pin_ms),
            ratio(wasm_ms, pin_ms),
            ratio(page_ms, pin_ms),
        ]
        out.append("| " + " | ".join(cells) + " |")
        # cross-checks and failures, as notes under the table
        if nat and not nat.get("ok"):
            notes.append(f"{r}: native export failed: {nat.get('error', '?')}")
        if wasm and not wasm.get("ok"):
            notes.append(f"{r}: wasm failed: {wasm.get('error', '?')}")
        if page and not page.get("ok"):
            notes.append(f"{r}: page: {page.get('status', 'failed')}: {page.get('error', '')}".rstrip(": "))
        if pin and dof is not None and pin.get("nv") != dof:
            notes.append(f"{r}: DOF differ: symdyn {dof}, Pinocchio nv {pin.get('nv')}")
        if wasm and wasm.get("ok") and dof is not None and wasm.get("dof") not in (None, dof):
            notes.append(f"{r}: DOF differ: native {dof}, wasm {wasm.get('dof')}")
        if wasm and wasm.get("ok") and wasm.get("same_c") is False:
            fd = wasm.get("forms_differ") or []
            notes.append(f"{r}: the wasm C differs from the native C: " + ("; ".join(fd) if fd else
                         "same forms and costs (pkg/ and target/release/symdyn built from different sources?)"))
        if page and page.get("ok") and page.get("runs", 0) < meta.get("page_runs", 0):
            notes.append(f"{r}: page measured {page.get('runs')} time(s) only ({page.get('stopped', '?')})")

    print("\n".join(out))
    print()
    n = meta.get("n", "?")
    print(f"native: `target/release/symdyn export ROBOT --lang c -o FILE` (writes FILE.c and FILE.h), whole process, "
          f"median of {n} runs after one warm-up ({meta.get('timer', '?')}); process start alone (`symdyn help`) "
          f"{fmt_ms(meta.get('help_ms'))} ms. peak RSS: `/usr/bin/time -f %M` of the warm-up run.")
    print(f"wasm: pkg/symdyn.js in Node {meta.get('node', '?')}, one fresh process per robot: generate(urdf) + "
          f"exportModel(model, 'c') + free(), median of {n} after the first (cold) call (\"1st\") and "
          f"{meta.get('wasm_warmup', '?')} warm-up calls; "
          "wasm mem = memory.buffer.byteLength after all runs of that robot.")
    print(f"page: headless Chromium {meta.get('chromium', '?')} (playwright-core), www/ served by "
          f"`node scripts/serve.mjs 0`; from the file input's change event to {meta.get('page_ready', '?')}; "
          f"median of up to {meta.get('page_runs', '?')} uploads of the same file, one after the other, and in brackets "
          f"the first of them (the page first loads PUMA 560, in {fmt_ms(meta.get('page_first_load_ms'))} ms). "
          "Page target and ratio: downloads.")
    print(f"Pinocchio {meta.get('pin_version', '?')}: `pinocchio.buildModelFromUrdf(URDF)` + `model.createData()` in "
          f"one Python process, median of {n} after one warm-up, measured right after the native runs of the same "
          "robot; ratios = symdyn time / that time (the native time includes process start, Pinocchio's does not).")
    print("targets (issue 9): native ≤ 20 ms for arms up to 7 DOF, ≤ 100 ms G1, ≤ 500 ms TIAGo; "
          "page < 500 ms Panda, < 1000 ms G1 after upload.")
    print(f"machine: {meta.get('cores', '?')} cores; load average at start {meta.get('load_start', '?')}, "
          f"at end {meta.get('load_end', '?')}; symdyn {meta.get('version', '?')}.")
    errs = meta.get("page_errors", [])
    for e in sorted(set(errs), key=errs.index):
        notes.append(f"uncaught page error ({errs.count(e)}×): {e}")
    for note in notes:
        print(f"note: {note}")


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "pin" and len(sys.argv) == 5:
        pin_main(*sys.argv[2:])
    elif len(sys.argv) == 3 and sys.argv[1] == "table":
        table_main(sys.argv[2])
    else:
        sys.exit(__doc__)
