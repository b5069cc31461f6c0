"""The analytic metric laws of the benchmark cases, written once for Gmsh and for Python.

Each law gives, as expression strings in x and y, the (not necessarily unit) short-side
direction X2 = (cx, cy), the short final edge length h2 along X2 and the long one h1 along
e1 = X2 rotated by +90 degrees.  The strings use only numbers, x, y, + - * /, parentheses and
sqrt, so they mean the same thing to Gmsh's expression evaluator (MathEvalAniso field) and to
Python's eval() (given math.sqrt); min(a, b) is written (a + b - sqrt((a - b)^2)) / 2.
The tensor is the project's convention, the one Gmsh/BAMG also use:

    M = e1 e1^T / h1^2 + e2 e2^T / h2^2,   e2 = X2 / |X2|, e1 = (-e2y, e2x)

Laws from Data/README.md and Data/make_cases.py.  fig11_domain is left out: its metric
inside the domain comes from Laplacian smoothing of boundary data, not from a formula.
"""

import math
import re


def _num(v):
    return repr(float(v))


_C110 = (_num(math.cos(math.radians(110.0))), _num(math.sin(math.radians(110.0))))
_C120 = (_num(math.cos(math.radians(120.0))), _num(math.sin(math.radians(120.0))))

def _min(a, b):
    return "((%s+%s-sqrt((%s-%s)*(%s-%s)))/2)" % (a, b, a, b, a, b)


_CYL_D = "(sqrt(x*x+y*y)-0.5)"
_CYL_HT = "(0.05+0.02*%s)" % _CYL_D
_CYL_HN = "(0.001+0.1*%s)" % _CYL_D

LAWS = {
    # X2 = normalize(y+80, x+80), h2 = 2.2, aspect 3 + x/50
    "fig10_disk": {"cx": "(y+80)", "cy": "(x+80)", "h2": "2.2", "h1": "(2.2*(3+x/50))"},
    # constant: long side at 30 degrees, h1 = 10, h2 = 2.5
    "rect30": {"cx": _C120[0], "cy": _C120[1], "h2": "2.5", "h1": "10.0"},
    # X2 = (0,1), h2 = 0.1 + 0.06 y, h1 = 2.5 (aspect max(1, 2.5/h2) = 2.5/h2 on 0 <= y <= 40)
    "boundary_layer": {"cx": "0.0", "cy": "1.0", "h2": "(0.1+0.06*y)", "h1": "2.5"},
    # X2 at 110 degrees, h2 = 2 + 0.02 x, aspect 2
    "holes_reentrant": {"cx": _C110[0], "cy": _C110[1], "h2": "(2+0.02*x)", "h1": "(2*(2+0.02*x))"},
    # X2 radial; at d = r - 0.5 (>= 0 at every point of the file), h1 = 0.05 + 0.02 d and
    # h2 = min(1e-3 + 0.1 d, h1)
    "cylinder_layer": {"cx": "x", "cy": "y", "h1": _CYL_HT, "h2": _min(_CYL_HN, _CYL_HT)},
}

# Cases whose metric has no closed formula for Gmsh: write_geo.py gives Gmsh the file's "Metric"
# array as a tensor view (a PostView background field), and the measurement takes the law from
# Data/make_cases.py itself. The step's metric is the intersection of its four walls' layers.
FUNCTION_LAWS = {"step_layers": "step_law", "ramp_layers": "ramp_law"}

CASES = list(LAWS) + list(FUNCTION_LAWS)


def _p(s):
    """s in parentheses unless it is a bare number or name or already enclosed."""
    s = s.strip()
    if re.fullmatch(r"[A-Za-z_][A-Za-z_0-9]*|[0-9.]+(e[-+]?[0-9]+)?", s):
        return s
    if s.startswith("(") and s.endswith(")"):
        depth = 0
        for i, ch in enumerate(s):
            depth += ch == "("
            depth -= ch == ")"
            if depth == 0 and i < len(s) - 1:
                break
        else:
            return s
    return "(" + s + ")"


def tensor_strings(case):
    """(M11, M12, M22) as expression strings in x and y."""
    law = LAWS[case]
    cx, cy, h1, h2 = _p(law["cx"]), _p(law["cy"]), _p(law["h1"]), _p(law["h2"])
    w1 = "(1/(%s*%s))" % (h1, h1)  # 1/h1^2, weight of e1 e1^T
    w2 = "(1/(%s*%s))" % (h2, h2)  # 1/h2^2, weight of e2 e2^T
    n2 = "(%s*%s+%s*%s)" % (cx, cx, cy, cy)  # |X2|^2
    m11 = "(%s*%s*%s+%s*%s*%s)/%s" % (cy, cy, w1, cx, cx, w2, n2)
    m12 = "%s*%s*(%s-%s)/%s" % (cx, cy, w2, w1, n2)
    m22 = "(%s*%s*%s+%s*%s*%s)/%s" % (cx, cx, w1, cy, cy, w2, n2)
    return m11, m12, m22


def tensor_function(case):
    """A Python function (x, y) -> (M11, M12, M22), compiled from the very strings given to Gmsh
    (or, for FUNCTION_LAWS, make_cases.py's law of the case)."""
    if case in FUNCTION_LAWS:
        import os
        import sys

        sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data"))
        import make_cases

        law = getattr(make_cases, FUNCTION_LAWS[case])

        def g(x, y):
            x2, h2, aspect = law(float(x), float(y))
            m = make_cases.metric_tensor(x2, h2, aspect)
            return m[0], m[1], m[4]

        return g
    codes = [compile(s, "<%s law>" % case, "eval") for s in tensor_strings(case)]

    def f(x, y):
        env = {"x": float(x), "y": float(y), "sqrt": math.sqrt}
        return tuple(eval(c, {"__builtins__": {}}, env) for c in codes)

    return f
