"""Random aqmesh command lines (a seeded fuzzer of the options' values).

Each run meshes a bundled input with one to three options drawn at random, each with a value drawn
from numbers in and out of range, NaN, infinities, junk, mode names and array names, or with a flag.
Every run must exit 0 (and leave its output file), 1 (bad input or meshing error) or 2 (bad command
line), the latter two with an "aqmesh: ..." message and no output file left, never a signal, never
a temporary file left behind, and within the timeout.

    FuzzCommandLine.py AQMESH DATA_DIR WORK_DIR [RUNS [SEED]]   (defaults 100 and 1)
"""
import os
import random
import subprocess
import sys

OPTIONS = ["--size-scale", "--feature-angle", "--max-boundary-turn", "--sagitta-ratio", "--seed",
           "--max-iterations", "--max-nodes", "--threads", "--size", "--aspect", "--angle",
           "--augment", "--valence-cost", "--alignment", "--smoothing",
           "--global-alignment-max-nodes", "--global-alignment-window", "--mode", "--score",
           "--initial", "--tensors",
           "--direction", "--hessian", "--elements", "--error-norm", "--min-size", "--max-size",
           "--max-aspect", "--gradation", "--cells", "--regions", "--periodic",
           "--periodic-rotation"]
VALUES = ["-1", "0", "1", "2.5", "7", "1e308", "-1e308", "nan", "inf", "-inf", "abc", "", "3x",
          "0x10", "100000000000000000000", "quad-dominant", "triangles", "all-quad", "paper",
          "metric", "phase", "quadtree", "Metric", "X2", "BaseSize", "NoSuch", "u", "u,v", "v,u,v", "u,",
          "quad", "quad8", "quad9", "Region", "100,0", "120,0", "0,80", "-120,0", "1,", "nan,0",
          "0,0", "1e308,0", "0,0,45", "0,0,90", "1,2", "0,0,0"]
FLAGS = ["--stats", "--no-cross-field", "--no-recut", "--no-defect-repair", "--no-slide",
         "--no-length-repair",
         "--no-global-alignment", "--interpolate-scattered", "--no-rotate",
         "--no-alignment-repair"]
CASES = ["rect30.vtp", "tiny_square.vtp", "holes_reentrant.vtp", "front_solution.vtp",
         "materials.vtp", "periodic_channel.vtp", "periodic_sector.vtp"]


def main():
    aqmesh, data, work = sys.argv[1:4]
    runs = int(sys.argv[4]) if len(sys.argv) > 4 else 100
    rng = random.Random(int(sys.argv[5]) if len(sys.argv) > 5 else 1)
    os.makedirs(work, exist_ok=True)
    failures = 0
    for run in range(runs):
        out = os.path.join(work, "fuzz_%d.vtu" % run)
        # Sometimes a Gmsh file too: both are written, or neither.
        outs = [out] + ([os.path.join(work, "fuzz_%d.msh" % run)] if rng.random() < 0.3 else [])
        args = [aqmesh, os.path.join(data, rng.choice(CASES))] + outs
        if rng.random() < 0.5:
            args += ["--tensors", "Metric"]
        for _ in range(rng.randint(1, 3)):
            if rng.random() < 0.25:
                args.append(rng.choice(FLAGS))
            else:
                args.append(rng.choice(OPTIONS))
                if rng.random() < 0.9:
                    args.append(rng.choice(VALUES))
        try:
            p = subprocess.run(args, capture_output=True, text=True, timeout=120)
        except subprocess.TimeoutExpired:
            print("FAIL: timeout:", " ".join(args[1:]))
            failures += 1
            continue
        messages = [l for l in p.stderr.splitlines()
                    if l.startswith("aqmesh: ") and not l.startswith("aqmesh: warning")]
        present = [os.path.exists(o) for o in outs]
        written = all(present)
        leftovers = [f for f in os.listdir(work)
                     if f.startswith("fuzz_%d." % run) and
                     f not in [os.path.basename(o) for o in outs]]
        if any(present) and not written:
            leftovers += [os.path.basename(o) for o, here in zip(outs, present) if here]
        problems = []
        if p.returncode not in (0, 1, 2):
            problems.append("exit code %d" % p.returncode)
        if (p.returncode == 0) != written:
            problems.append("output %s with exit code %d"
                            % ("written" if written else "missing", p.returncode))
        if p.returncode in (1, 2) and not messages:
            problems.append("no 'aqmesh: ...' message")
        if leftovers:
            problems.append("left behind: %s" % leftovers)
        print("%d: %s -> %d %s" % (run, " ".join(args[2 + len(outs):]), p.returncode,
                                  messages[0][:120] if messages else ""))
        if problems:
            print("FAIL: %s: %s" % (" ".join(args[1:]), "; ".join(problems)))
            failures += 1
        for o, here in zip(outs, present):
            if here:
                os.remove(o)
    print("%d runs, %d failures" % (runs, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
