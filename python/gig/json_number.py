"""A double as gig's JSON writer (nlohmann::json 3.x, dump()) writes it.

nlohmann::json prints doubles with Grisu2 (Loitsch 2010, as nlohmann's
to_chars implements it): a decimal that reads back as the same double, the
shortest one in most cases but, in about 1 case in 1000, one with 17
digits where 16 would do. So repr() is not its text; this is the same
algorithm step for step, so that a frame written back equals sweep.csv
byte for byte. Then the layout: fixed notation for 1e-4 <= |x| < 1e15
("0.5", "12.0"), else d.ddde±XX; non-finite doubles as "null".
"""

import math
import struct

_MASK64 = (1 << 64) - 1
_ALPHA = -60
_MIN_DEC_EXP, _DEC_STEP = -300, 8


def _cached_power(k):
    """10^k as f·2^e with 2^63 <= f < 2^64, f rounded to nearest (exact
    integer arithmetic; the table nlohmann::json compiles in)."""
    if k >= 0:
        num, den = 10 ** k, 1
    else:
        num, den = 1, 10 ** -k
    e = (num.bit_length() - den.bit_length()) - 64
    while True:
        scaled_num, scaled_den = (num, den << e) if e >= 0 else (num << -e, den)
        f = (2 * scaled_num + scaled_den) // (2 * scaled_den)  # round half up
        if f >= 1 << 64:
            e += 1
        elif f < 1 << 63:
            e -= 1
        else:
            return f, e


_CACHED = [(*_cached_power(k), k) for k in range(_MIN_DEC_EXP, 325, _DEC_STEP)]


def _mul(xf, xe, yf, ye):
    # The upper 64 bits of the 128-bit product, rounded (ties up).
    return ((xf * yf + (1 << 63)) >> 64) & _MASK64, xe + ye + 64


def _normalize(f, e):
    shift = 64 - f.bit_length()
    return f << shift, e - shift


def _boundaries(value):
    bits = struct.unpack("<Q", struct.pack("<d", value))[0]
    big_e, small_f = bits >> 52, bits & ((1 << 52) - 1)
    if big_e == 0:
        vf, ve = small_f, 1 - 1075
    else:
        vf, ve = small_f + (1 << 52), big_e - 1075
    closer = small_f == 0 and big_e > 1
    plus = _normalize(2 * vf + 1, ve - 1)
    mf, me = (4 * vf - 1, ve - 2) if closer else (2 * vf - 1, ve - 1)
    minus = (mf << (me - plus[1]), plus[1])
    return _normalize(vf, ve), minus, plus


def _round(digits, dist, delta, rest, ten_k):
    while rest < dist and delta - rest >= ten_k and (rest + ten_k < dist or dist - rest > rest + ten_k - dist):
        digits[-1] -= 1
        rest += ten_k


def grisu2(value):
    """(digits, decimal exponent) with value = digits · 10^exponent, for a
    finite value > 0."""
    w, m_minus, m_plus = _boundaries(value)
    f = _ALPHA - m_plus[1] - 1
    k = int(f * 78913 / (1 << 18)) + (f > 0)  # C++ integer division truncates toward zero
    cf, ce, ck = _CACHED[(-_MIN_DEC_EXP + k + _DEC_STEP - 1) // _DEC_STEP]
    w = _mul(*w, cf, ce)
    lo = _mul(*m_minus, cf, ce)
    hi = _mul(*m_plus, cf, ce)
    minus_f, plus_f, e = lo[0] + 1, hi[0] - 1, hi[1]
    exponent = -ck
    delta, dist = plus_f - minus_f, plus_f - w[0]
    one = 1 << -e
    p1, p2 = plus_f >> -e, plus_f & (one - 1)
    digits = []
    n = len(str(p1))
    pow10 = 10 ** (n - 1)
    while n > 0:
        d, p1 = divmod(p1, pow10)
        digits.append(d)
        n -= 1
        rest = (p1 << -e) + p2
        if rest <= delta:
            exponent += n
            _round(digits, dist, delta, rest, pow10 << -e)
            return digits, exponent
        pow10 //= 10
    m = 0
    while True:
        p2 *= 10
        digits.append(p2 >> -e)
        p2 &= one - 1
        m += 1
        delta *= 10
        dist *= 10
        if p2 <= delta:
            break
    exponent -= m
    _round(digits, dist, delta, p2, one)
    return digits, exponent


def json_number_text(x):
    """x as nlohmann::json dumps a double."""
    if not math.isfinite(x):
        return "null"
    sign = "-" if math.copysign(1.0, x) < 0 else ""
    if x == 0:
        return sign + "0.0"
    digits, exponent = grisu2(abs(x))
    d = "".join(map(str, digits))
    k, n = len(d), len(d) + exponent  # n: where the decimal point goes
    if k <= n <= 15:
        text = d + "0" * (n - k) + ".0"
    elif 0 < n <= 15:
        text = d[:n] + "." + d[n:]
    elif -4 < n <= 0:
        text = "0." + "0" * (-n) + d
    else:
        e = n - 1
        text = d[0] + ("." + d[1:] if k > 1 else "") + "e" + ("-" if e < 0 else "+") + f"{abs(e):02d}"
    return sign + text
