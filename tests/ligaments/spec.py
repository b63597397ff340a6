"""What the ligament tests hold the code to: the paper's ligament names and a scalar law."""

LOWER = ["C2_C3", "C3_C4", "C4_C5", "C5_C6", "C6_C7", "C7_T1"]
CERVICAL_49 = (
    [f"{t}_{lv}" for lv in LOWER for t in ("ALL", "PLL", "LF", "ISL")]
    + [f"CL_{lv}_{s}" for lv in LOWER for s in "lr"]
    + ["TL_C1", "AL_C0_C2_l", "AL_C0_C2_r", "APL_C0_C2", "TM_C0_C2", "AAOM_C0_C1", "PAOM_C0_C1"]
    + ["AAAM_C1_C2", "PAAM_C1_C2", "CL_C0_C1_l", "CL_C0_C1_r", "CL_C1_C2_l", "CL_C1_C2_r"]
)
LUMBAR_35 = [
    name
    for lv in ("L1_L2", "L2_L3", "L3_L4", "L4_L5", "L5_S1")
    for name in (
        f"ALL_{lv}",
        f"PLL_{lv}",
        f"LF_{lv}",
        f"ISL_{lv}",
        f"SSL_{lv}",
        f"CL_{lv}_l",
        f"CL_{lv}_r",
    )
]


def reference_force(eps, rate, k, l0, eps_b, eps_f, c):
    """Slow scalar transcription of eq 10-11 with the failure plateau."""
    if eps <= 0.0:
        return 0.0
    if eps < eps_b:
        f_e = k * l0 * eps * eps / (2.0 * eps_b)
    elif eps < eps_f:
        f_e = k * l0 * (eps - eps_b / 2.0)
    else:
        f_e = k * l0 * (eps_f - eps_b / 2.0)
    return f_e * (1.0 + c * rate) if rate > 0.0 else f_e
