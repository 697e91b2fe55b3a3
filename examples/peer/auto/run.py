#!/usr/bin/env python3
"""run.py: the AUTO-07p peer check of the default joint's frequency response.

Usage: python3 run.py OUTDIR [--no-check-start] [--period-doubled]

Continues the periodic orbits of the default joint at a = 1 over the drive
frequency f in [1, 40] with AUTO-07p (joint.c, c.joint), from three starts
that joint-ode.c integrates to a steady state with the same right-hand side:

  lower   the orbit at f = 1 from rest, continued up in f;
  upper   the orbit at f = 40 from rest, continued down in f;
  check   the large-amplitude orbit at f = 15 from theta = 90 deg,
          omega = 8000 deg per unit time, continued up to f = 40 (it
          should end on the upper branch's start; skipped with
          --no-check-start);

then switches branches at every branch point (BP) found, in both
directions (asym+, asym-: the two orbits of a symmetry-breaking pitchfork),
and with --period-doubled at the first period doubling (PD) of each of
those new branches, onto the orbit of twice the period (its p2p and bias
over the doubled period).
AUTO detects folds (LP), branch points (BP), period doubling (PD) and torus
bifurcations (TR, printed NS); stability is AUTO's, from the Floquet
multipliers.

Prints to stdout one line per event:
    event TYPE f p2p_deg bias_deg branch
and writes OUTDIR/branches.txt: for each branch a '# branch NAME' line,
then its points 'f p2p_deg bias_deg stable' (stable 1/0), a blank line
between branches.  Work files (AUTO's b., s., d. files) stay in OUTDIR.
"""
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
AUTO_DIR = os.environ.get("AUTO_DIR", "/usr/lib/auto-07p")
DEG = 180 / math.pi
# AUTO's point types for boundary value problems (IPS = 2)
TYPES = {5: "LP", 6: "BP", 7: "PD", 8: "NS"}
# Near f = 1 the unstable large-amplitude orbits approach theta = 0 or 180
# deg, where the moment arms vanish; their Floquet multipliers reach 1e14
# and overflow (AUTO prints 1.79769+308, FLOWKM warns), and AUTO's BP and
# stability tests there are not resolved (whether such a BP is found
# changes with NTST and EPSS).  An event at a point whose largest
# multiplier exceeds HUGE_MULT is listed apart, and no branch is switched
# at it.
HUGE_MULT = 1e100


def atof(v):
    """A Fortran number, also as AUTO writes the huge ones ('1.79769+308')."""
    v = v.replace("D", "E")
    if "E" not in v and ("+" in v[1:] or "-" in v[1:]):
        k = max(v.rfind("+"), v.rfind("-"))
        v = v[:k] + "E" + v[k:]
    return float(v)


def read_b(path):
    """The points of an AUTO b-file: (pt, ty, par) with par[i] = PAR(i)."""
    names, rows = None, []
    with open(path) as fh:
        for line in fh:
            w = line.split()
            if not w:
                continue
            if w[0] == "0":
                if len(w) > 2 and w[1] == "PT" and w[2] == "TY":
                    # column names after BR: PT TY LAB then the values,
                    # some of them two words ('MAX U(1)')
                    head = line.split("LAB", 1)[1]
                    names = [n.strip() for n in head.split("  ") if n.strip()]
                continue
            pt, ty = int(w[1]), int(w[2])
            vals = [atof(v) for v in w[4:]]
            par = dict(zip(names, vals))
            par["LAB"] = int(w[3])
            rows.append((pt, ty, par))
    return rows


def read_d_floquet(path):
    """The largest modulus of the nontrivial Floquet multipliers per point
    number, from an AUTO d-file (the last block printed for that point).
    AUTO puts the multiplier nearest 1 (the trivial one) first; of the
    other three, the oscillator's is exp(-20) (joint.c) and the largest is
    the joint's."""
    mult = {}
    with open(path) as fh:
        for line in fh:
            w = line.split()
            if len(w) >= 8 and w[2] == "Multiplier" and w[3] != "1":
                pt = abs(int(w[1]))
                if w[3] == "2":
                    mult[pt] = 0.0
                mult[pt] = max(mult.get(pt, 0.0), atof(w[-1]))
    return mult


def phase0_state(sol):
    """theta_deg, omega_deg of an AUTO periodic solution where the drive's
    phase is 0, (X, Y) = (-1, 0) with Y rising: where joint-ode starts, so
    that 'joint-ode orbit F ... THETA OMEGA' starts on this orbit.  Linear
    interpolation between AUTO's stored points (a start, not a result)."""
    t, c = sol.indepvararray, sol.coordarray
    for j in range(len(t) - 1):
        y0, y1 = c[3][j], c[3][j + 1]
        if y0 <= 0 < y1 and c[2][j] < 0:
            a = y0 / (y0 - y1)
            x = c[0][j] + a * (c[0][j + 1] - c[0][j])
            om = c[1][j] + a * (c[1][j + 1] - c[1][j])
            return 90 + x * DEG, om * DEG
    return float("nan"), float("nan")


def in_range(f):
    """f in [1, 40], with AUTO's location tolerance for the UZ points at
    the ends (about 1e-7 here)."""
    return 1 - 1e-6 <= f <= 40 + 1e-6


def metrics(par):
    """f, p2p_deg, bias_deg of a b-file row (pvls's PAR(12)-PAR(14))."""
    return (par["PAR(1)"], (par["PAR(12)"] - par["PAR(13)"]) * DEG, par["PAR(14)"] * DEG)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    check_start = "--no-check-start" not in sys.argv[1:]
    doubled = "--period-doubled" in sys.argv[1:]
    if len(args) != 1:
        sys.stderr.write(__doc__)
        return 2
    out = os.path.abspath(args[0])
    os.makedirs(out, exist_ok=True)
    for f in ("joint.c", "c.joint", "joint-ode.c"):
        shutil.copy(os.path.join(HERE, f), out)
    os.chdir(out)
    cc = os.environ.get("CC", "cc")
    subprocess.check_call([cc, "-std=c11", "-O2", "-I" + os.path.join(AUTO_DIR, "include"),
                           "-I/usr/include", "-o", "joint-ode", "joint-ode.c", "-lm"])

    def orbit(name, f, periods, sub, *state):
        # 1000 samples per period (even: the clip's kinks on step boundaries)
        with open(name + ".dat", "w") as fh, open("auto.log", "a") as log:
            subprocess.check_call(["./joint-ode", "orbit", repr(f), str(periods), "1000",
                                   str(sub)] + [repr(s) for s in state], stdout=fh, stderr=log)

    # Steady states: the slowest joint multiplier is exp(-15 T) per period
    # (c/(2J) = 15), so 20 periods at f = 0.95 and 400 at f = 41 leave
    # < 1e-30 and < 1e-60; joint-ode logs the last period's change.
    orbit("start-lower", 0.95, 20, 4)
    orbit("start-upper", 41.0, 400, 1)
    if check_start:
        orbit("start-check", 15.0, 300, 4, 90.0, 8000.0)

    sys.path.insert(0, os.path.join(AUTO_DIR, "python"))
    import auto  # noqa: E402  (AUTO's Python interface)

    extra = {}
    for kv in os.environ.get("AUTO_CONSTANTS", "").split():
        k, v = kv.split("=")
        extra[k] = float(v) if "." in v or "e" in v else int(v)

    def cont(name, start=None, **kw):
        kw.update(extra)
        # AUTO and the compiler write to file descriptors 1 and 2: the log
        sys.stdout.flush()
        sys.stderr.flush()
        saved, saved_err = os.dup(1), os.dup(2)
        with open("auto.log", "a") as log:
            os.dup2(log.fileno(), 1)
            os.dup2(log.fileno(), 2)
            try:
                if start is not None:
                    r = auto.run(start, e="joint", c="joint", **kw)
                else:
                    r = auto.run(e="joint", c="joint", **kw)
                auto.save(r, name)
            finally:
                sys.stdout.flush()
                os.dup2(saved, 1)
                os.dup2(saved_err, 2)
                os.close(saved)
                os.close(saved_err)
        return r

    runs = []   # (branch name, AUTO result, description, parent BP f or None)
    r = cont("lower", dat="start-lower", PAR={1: 0.95, 2: 1.0, 11: 1 / 0.95}, DS=0.01)
    runs.append(("lower", r, "from the orbit at f = 0.95 (joint from rest), f increasing", None))
    r = cont("upper", dat="start-upper", PAR={1: 41.0, 2: 1.0, 11: 1 / 41.0}, DS=-0.01)
    runs.append(("upper", r, "from the orbit at f = 41 (joint from rest), f decreasing", None))
    # branch switching at every BP of those two, both directions
    for name, r, _, _ in list(runs):
        mult = read_d_floquet("d." + name)
        bps = [bp for bp in r("BP") if in_range(bp["PAR(1)"])
               and mult.get(abs(bp["PT"]), 0.0) <= HUGE_MULT]
        for k, bp in enumerate(bps):
            for sign, tag in ((1, "+"), (-1, "-")):
                bname = "%s-bp%d%s" % (name, k + 1, tag)
                rb = cont(bname, bp, ISW=-1, DS=sign * 0.01)
                runs.append((bname, rb, "branch switch at BP %d of %s (f %.6f), DS %+g" %
                             (k + 1, name, bp["PAR(1)"], sign * 0.01), bp["PAR(1)"]))
    if doubled:
        for name, r, _, bp_f in list(runs):
            if bp_f is None:
                continue
            mult = read_d_floquet("d." + name)
            pds = [pd for pd in r("PD") if in_range(pd["PAR(1)"])
                   and mult.get(abs(pd["PT"]), 0.0) <= HUGE_MULT]
            if pds:
                # the doubled orbit's two directions are one orbit shifted
                # by a drive period: one run
                pname = name + "-pd1"
                rp = cont(pname, pds[0], ISW=-1, DS=0.01)
                runs.append((pname, rp, "branch switch at PD 1 of %s (f %.6f): period 2/f"
                             % (name, pds[0]["PAR(1)"]), None))
    check = None
    if check_start:
        check = cont("check", dat="start-check", PAR={1: 15.0, 2: 1.0, 11: 1 / 15.0}, DS=0.01)

    events, dropped, unresolved, lines, segments = [], [], [], [], []
    for name, result, desc, bp_f in runs:
        mult = read_d_floquet("d." + name)
        rows = [row for row in read_b("b." + name) if in_range(row[2]["PAR(1)"])]
        lines.append("# branch %s: %s" % (name, desc))
        seg = None
        for pt, ty, par in rows:
            f, p2p, bias = metrics(par)
            stable = 1 if pt < 0 else 0
            lines.append("%.10g %.10g %.10g %d" % (f, p2p, bias, stable))
            if ty > 0 and ty % 10 in TYPES:
                ev = (TYPES[ty % 10], f, p2p, bias, name, phase0_state(result(par["LAB"])))
                # a pitchfork's new branch leaves the BP at df/ds = 0: AUTO
                # reports that tangency as a fold at the start; it is the BP
                if ev[0] == "LP" and bp_f is not None and abs(f - bp_f) < 1e-6 * bp_f:
                    dropped.append(ev)
                elif mult.get(abs(pt), 0.0) > HUGE_MULT:
                    unresolved.append(ev + (mult[abs(pt)],))
                else:
                    events.append(ev)
            if seg is None or seg[1] != stable:
                seg = [name, stable, f, f, p2p, p2p, bias, bias]
                segments.append(seg)
            seg[3], seg[5], seg[7] = f, p2p, bias
        lines.append("")
    with open("branches.txt", "w") as fh:
        fh.write("\n".join(lines))

    print("# AUTO-07p peer check: default joint, a = 1, f in [1, 40]; points in %s"
          % os.path.join(out, "branches.txt"))
    print("# event type f p2p_deg bias_deg branch")
    for ty, f, p2p, bias, name, _ in events:
        print("event %s %.8f %.6f %.6f %s" % (ty, f, p2p, bias, name))
    print("# start type f theta_deg omega_deg branch: the event's orbit at the drive's phase 0")
    for ty, f, p2p, bias, name, state in events:
        print("start %s %.8f %.10g %.10g %s" % (ty, f, state[0], state[1], name))
    for ty, f, p2p, bias, name, _, m in unresolved:
        print("# unresolved: %s at f %.8f on %s (p2p %.6f deg), Floquet multipliers %.6g"
              % (ty, f, name, p2p, m))
    for ty, f, p2p, bias, name, _ in dropped:
        print("# not an event: %s at f %.8f on %s, the pitchfork's tangency at its BP"
              % (ty, f, name))
    print("# segment branch stable f_from f_to p2p_from p2p_to bias_from bias_to")
    for name, stable, f0, f1, p0, p1, b0, b1 in segments:
        print("segment %s %d %.6f %.6f %.6f %.6f %.6f %.6f" % (name, stable, f0, f1, p0, p1, b0, b1))
    print("# uz branch f p2p_deg bias_deg stable floquet (the labelled frequencies;"
          " floquet: the largest nontrivial multiplier modulus, 6 digits)")
    for name, _, _, _ in runs:
        mult = read_d_floquet("d." + name)
        for pt, ty, par in read_b("b." + name):
            if ty == -4 and in_range(par["PAR(1)"]):
                f, p2p, bias = metrics(par)
                print("uz %s %.10g %.8f %.8f %d %.6g" % (name, f, p2p, bias, 1 if pt < 0 else 0,
                                                        mult.get(abs(pt), float("nan"))))
    if check is not None:
        rows = read_b("b.check")
        end = [metrics(par) for pt, ty, par in rows if ty == -4 and abs(par["PAR(1)"] - 40) < 1e-6]
        ref = [metrics(par) for pt, ty, par in read_b("b.upper")
               if ty == -4 and abs(par["PAR(1)"] - 40) < 1e-6]
        if end and ref:
            print("check start-f15 %.8f %.8f upper-f40 %.8f %.8f"
                  % (end[0][1], end[0][2], ref[0][1], ref[0][2]))
        else:
            print("check start-f15 nan nan upper-f40 nan nan")
    return 0


if __name__ == "__main__":
    sys.exit(main())
