"""Estimates and their 95 % intervals as the report prints them."""
import laws


def bound(value, alternative=None):
    """An estimate or an interval's end to three significant digits, or more where three would
    print it as the alternative it differs from (1.0004 against 1)."""
    for digits in range(3, 9):
        text = f"{value:.{digits}g}"
        if alternative is None or value == alternative or float(text) != alternative:
            break
    return text


def with_ci(estimate, ci, m, alternative=None):
    """An estimate with its 95 % interval, or without one below laws.MIN_M realisations."""
    if estimate is None or estimate != estimate:
        return "–"
    if m < laws.MIN_M:
        return f"{estimate:.3g} (no interval)"
    return f"{bound(estimate, alternative)} [{bound(ci[0], alternative)}, {bound(ci[1], alternative)}]"


def side(ci, alternative):
    """-1 when the interval lies below the alternative, +1 above it, 0 when it holds it."""
    return -1 if ci[1] < alternative else 1 if ci[0] > alternative else 0
