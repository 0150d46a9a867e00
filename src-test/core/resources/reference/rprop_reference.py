#!/usr/bin/env python3
"""Independent reference trajectories for evojoint's RPROP trainer.

Plain Python (no numpy), written from the papers rather than from evojoint's code:
  M. Riedmiller and H. Braun, "A direct adaptive method for faster backpropagation learning: the RPROP
  algorithm", ICNN 1993 (Rprop+, with weight backtracking, and Rprop- without it);
  C. Igel and M. Huesken, "Improving the Rprop learning algorithm", NC 2000 (iRprop+, iRprop-).

Network: 4 inputs, 3 logistic hidden units, 4 identity outputs, fully connected between adjacent layers, a
bias on every non-input unit. Loss E = SSE / 2 over all patterns (full batch). Fixed weights and patterns
below. For each variant and initial step the script prints the SSE before the first update and after each
of EPOCHS updates. The backward pass checks itself against finite differences before anything is printed.

Run:  python3 rprop_reference.py > rprop-reference.txt
Output lines (node numbering: inputs 0-3, hidden 4-6, outputs 7-10):
  pattern i0 i1 i2 i3 t0 t1 t2 t3
  weight FROM TO VALUE
  bias NODE VALUE
  trajectory VARIANT INITIAL_STEP e0 e1 ... eEPOCHS
"""
import math

ETA_PLUS, ETA_MINUS = 1.2, 0.5
STEP_MIN, STEP_MAX = 1e-6, 50.0
# 0.1 is Table I's; with 0.5 the error rises now and then, so iRprop+ backtracks and differs from iRprop-
INITIAL_STEPS = (0.1, 0.5)
EPOCHS = 60

W_IH = [[-0.3523, -0.6983, 0.3019, -0.8551], [0.0718, -0.2686, -0.884, 0.0149],
        [-0.925, -0.1327, -0.8603, -0.8186]]          # W_IH[h][i]: input i -> hidden h
B_H = [-0.0755, 0.3269, -0.3762]
W_HO = [[-0.5535, 0.2549, 0.8954], [0.1542, -0.2066, 0.9525], [-0.9068, 0.7169, -0.4208],
        [-0.7115, -0.7644, -0.383]]                   # W_HO[o][h]: hidden h -> output o
B_O = [0.3161, -0.3193, 0.0816, 0.1389]

PATTERNS = [
    ([-0.255, 0.095, -0.874, -0.881], [-0.588, 0.361, -0.145, -0.372]),
    ([0.171, -0.094, -0.4, 0.589], [0.398, -0.512, 0.149, 0.05]),
    ([0.75, 0.459, -0.424, 0.96], [-0.764, -0.164, 0.514, -0.696]),
    ([-0.022, -0.922, 0.336, 0.529], [0.146, 0.751, -0.373, 0.391]),
    ([0.189, 0.16, -0.088, 0.68], [0.889, -0.052, 0.328, -0.879]),
    ([0.403, 0.294, 0.986, 0.644], [-0.431, -0.228, 0.337, -0.955]),
    ([-0.077, -0.664, -0.766, -0.882], [0.536, -0.741, -0.505, -0.218]),
    ([0.743, -0.839, -0.102, 0.099], [0.767, 0.639, 0.728, -0.443]),
    ([-0.169, -0.282, 0.768, 0.915], [-0.698, -0.648, -0.536, -0.533]),
    ([-0.03, 0.178, -0.475, -0.992], [-0.162, -0.261, 0.133, 0.906]),
    ([0.381, 0.031, 0.235, 0.352], [-0.892, 0.799, 0.56, 0.749]),
    ([0.596, -0.215, -0.202, -0.793], [0.269, -0.876, -0.865, -0.582]),
    ([-0.675, -0.32, -0.895, -1.0], [-0.697, -0.797, -0.273, -0.949]),
    ([0.749, 0.228, -0.703, -0.495], [-0.305, -0.272, -0.754, 0.698]),
    ([0.986, -0.068, -0.032, -0.828], [-0.796, -0.315, -0.47, 0.658]),
    ([-0.677, -0.954, 0.902, 0.057], [-0.707, 0.086, -0.946, 0.056]),
    ([0.957, 0.727, 0.392, -0.478], [-0.267, -0.666, 0.544, 0.065]),
    ([0.558, -0.341, -0.554, 0.623], [0.97, 0.705, 0.612, 0.637]),
    ([0.48, -0.547, 0.035, -0.289], [-0.942, -0.944, -0.441, -0.482]),
    ([0.385, 0.913, -0.106, 0.874], [0.976, 0.91, -0.271, -0.559]),
]

NI, NH, NO = 4, 3, 4


def pack():
    """The parameters as one flat list: W_IH row-major, B_H, W_HO row-major, B_O."""
    return [w for row in W_IH for w in row] + list(B_H) + [w for row in W_HO for w in row] + list(B_O)


def unpack(p):
    k = 0
    wih = [[0.0] * NI for _ in range(NH)]
    for h in range(NH):
        for i in range(NI):
            wih[h][i] = p[k]; k += 1
    bh = p[k:k + NH]; k += NH
    who = [[0.0] * NH for _ in range(NO)]
    for o in range(NO):
        for h in range(NH):
            who[o][h] = p[k]; k += 1
    bo = p[k:k + NO]
    return wih, bh, who, bo


def logistic(x):
    return 1.0 / (1.0 + math.exp(-x))


def loss_and_grad(p):
    """(SSE, gradient of SSE/2) at p."""
    wih, bh, who, bo = unpack(p)
    g_wih = [[0.0] * NI for _ in range(NH)]
    g_bh = [0.0] * NH
    g_who = [[0.0] * NH for _ in range(NO)]
    g_bo = [0.0] * NO
    sse = 0.0
    for x, t in PATTERNS:
        h = [logistic(bh[j] + sum(wih[j][i] * x[i] for i in range(NI))) for j in range(NH)]
        y = [bo[o] + sum(who[o][j] * h[j] for j in range(NH)) for o in range(NO)]
        e = [y[o] - t[o] for o in range(NO)]
        sse += sum(v * v for v in e)
        dh = [0.0] * NH
        for o in range(NO):           # identity outputs: delta = error
            g_bo[o] += e[o]
            for j in range(NH):
                g_who[o][j] += e[o] * h[j]
                dh[j] += e[o] * who[o][j]
        for j in range(NH):           # logistic hidden units: f' = h (1 - h)
            d = dh[j] * h[j] * (1.0 - h[j])
            g_bh[j] += d
            for i in range(NI):
                g_wih[j][i] += d * x[i]
    grad = [v for row in g_wih for v in row] + g_bh + [v for row in g_who for v in row] + g_bo
    return sse, grad


def sign(v):
    return (v > 0) - (v < 0)


def train(variant, step0):
    """SSE before the first update and after each of EPOCHS updates."""
    w = pack()
    n = len(w)
    delta = [step0] * n          # per-weight update values
    g_prev = [0.0] * n           # previous gradient (0 after a sign change in the forgetting variants)
    dw_prev = [0.0] * n          # previous weight change (for backtracking)
    e_prev = math.inf
    out = []
    for epoch in range(EPOCHS + 1):
        e, g = loss_and_grad(w)
        out.append(e)
        if epoch == EPOCHS:
            break
        for k in range(n):
            c = g_prev[k] * g[k]
            if variant == "rprop+":
                if c > 0:
                    delta[k] = min(delta[k] * ETA_PLUS, STEP_MAX)
                    dw_prev[k] = -sign(g[k]) * delta[k]
                    w[k] += dw_prev[k]
                    g_prev[k] = g[k]
                elif c < 0:
                    delta[k] = max(delta[k] * ETA_MINUS, STEP_MIN)
                    w[k] -= dw_prev[k]           # backtrack
                    dw_prev[k] = 0.0
                    g_prev[k] = 0.0              # no adaptation next epoch
                else:
                    dw_prev[k] = -sign(g[k]) * delta[k]
                    w[k] += dw_prev[k]
                    g_prev[k] = g[k]
            elif variant == "rprop-":
                if c > 0:
                    delta[k] = min(delta[k] * ETA_PLUS, STEP_MAX)
                elif c < 0:
                    delta[k] = max(delta[k] * ETA_MINUS, STEP_MIN)
                w[k] -= sign(g[k]) * delta[k]
                g_prev[k] = g[k]
            elif variant == "irprop+":
                if c > 0:
                    delta[k] = min(delta[k] * ETA_PLUS, STEP_MAX)
                    dw_prev[k] = -sign(g[k]) * delta[k]
                    w[k] += dw_prev[k]
                    g_prev[k] = g[k]
                elif c < 0:
                    delta[k] = max(delta[k] * ETA_MINUS, STEP_MIN)
                    if e > e_prev:               # backtrack only when the error went up
                        w[k] -= dw_prev[k]
                    dw_prev[k] = 0.0
                    g_prev[k] = 0.0
                else:
                    dw_prev[k] = -sign(g[k]) * delta[k]
                    w[k] += dw_prev[k]
                    g_prev[k] = g[k]
            elif variant == "irprop-":
                gk = g[k]
                if c > 0:
                    delta[k] = min(delta[k] * ETA_PLUS, STEP_MAX)
                elif c < 0:
                    delta[k] = max(delta[k] * ETA_MINUS, STEP_MIN)
                    gk = 0.0                     # forget: no step now, no adaptation next epoch
                w[k] -= sign(gk) * delta[k]
                g_prev[k] = gk
            else:
                raise ValueError(variant)
        e_prev = e
    return out


def check_gradient():
    """The backward pass against central differences of SSE/2, so the reference checks itself."""
    p = pack()
    _, g = loss_and_grad(p)
    h = 1e-6
    for k in range(len(p)):
        q = list(p); q[k] += h
        ep = loss_and_grad(q)[0]
        q[k] -= 2 * h
        em = loss_and_grad(q)[0]
        fd = (ep - em) / (4 * h)
        assert abs(fd - g[k]) <= 1e-6 * max(1.0, abs(g[k])), (k, fd, g[k])


def main():
    check_gradient()
    print("# Generated by rprop_reference.py (independent plain-Python RPROP); do not edit by hand.")
    print("# settings etaPlus=%r etaMinus=%r minStep=%r maxStep=%r epochs=%d"
          % (ETA_PLUS, ETA_MINUS, STEP_MIN, STEP_MAX, EPOCHS))
    for x, t in PATTERNS:
        print("pattern " + " ".join(repr(v) for v in x + t))
    for h in range(NH):
        for i in range(NI):
            print("weight %d %d %r" % (i, NI + h, W_IH[h][i]))
    for o in range(NO):
        for h in range(NH):
            print("weight %d %d %r" % (NI + h, NI + NH + o, W_HO[o][h]))
    for h in range(NH):
        print("bias %d %r" % (NI + h, B_H[h]))
    for o in range(NO):
        print("bias %d %r" % (NI + NH + o, B_O[o]))
    for step0 in INITIAL_STEPS:
        for v in ("rprop+", "rprop-", "irprop+", "irprop-"):
            print("trajectory %s %r " % (v, step0) + " ".join(repr(e) for e in train(v, step0)))


if __name__ == "__main__":
    main()
