"""C30 single-precision floats (emu/arith/formats.hpp) in numpy.

A word is e (bits 31-24, two's complement), s (bit 23), f (bits 22-0):
s = 0: (1 + f / 2^23) * 2^e; s = 1: (-2 + f / 2^23) * 2^e; e = -128 is zero.
Every C30 single is exactly a float64; to_float32 is exact except below
2^-126 (IEEE subnormals) and for -2^128 (which becomes -inf).
"""
import numpy as np


def to_float64(words):
    """C30 single words (any integer array) -> float64, exactly."""
    w = np.asarray(words, dtype=np.uint32)
    e = (w >> np.uint32(24)).astype(np.uint8).view(np.int8).astype(np.int32)
    s = (w >> np.uint32(23)) & np.uint32(1)
    f = (w & np.uint32(0x7FFFFF)).astype(np.float64) / float(1 << 23)
    mant = np.where(s == 0, 1.0 + f, -2.0 + f)
    out = np.ldexp(mant, e)
    return np.where(e == -128, 0.0, out)


def to_float32(words):
    """C30 single words -> IEEE float32 (the DBC's 'bus view')."""
    with np.errstate(over="ignore"):
        return to_float64(words).astype(np.float32)


def from_float64(values):
    """float64 -> C30 single words, rounded to nearest, saturating (test data; c30float encode is the reference).

    """
    v = np.asarray(values, dtype=np.float64)
    out = np.full(v.shape, 0x80000000, dtype=np.uint32)
    finite_nonzero = np.isfinite(v) & (v != 0)
    m, e = np.frexp(np.where(finite_nonzero, v, 1.0))  # v = m * 2^e, 0.5 <= |m| < 1
    neg = m < 0
    # positive: v = (1 + f/2^23) 2^(e-1); negative: v = (-2 + f/2^23) 2^E with -2 <= v/2^E < -1
    exp_pos = e - 1
    frac_pos = np.floor((np.abs(m) * 2.0 - 1.0) * (1 << 23) + 0.5)
    # negative: |v| = (2 - f/2^23) 2^E, |v|/2^E in (1, 2]
    mag = np.abs(m) * 2.0  # in [1, 2)
    exp_neg = np.where(mag == 1.0, e - 2, e - 1)
    mag = np.where(mag == 1.0, 2.0, mag)
    frac_neg = np.floor((2.0 - mag) * (1 << 23) + 0.5)
    exp = np.where(neg, exp_neg, exp_pos).astype(np.int64)
    frac = np.where(neg, frac_neg, frac_pos).astype(np.int64)
    carry = frac >= (1 << 23)
    exp = np.where(carry & ~neg, exp + 1, exp)
    frac = np.where(carry & ~neg, 0, frac)
    # negative rounding down to f = 2^23 would be (-2 + 1) 2^E = -2^E = (-2 + 0) 2^(E-1)
    exp = np.where(carry & neg, exp - 1, exp)
    frac = np.where(carry & neg, 0, frac)
    over = exp > 127
    under = exp < -127
    word = ((exp & 0xFF).astype(np.uint32) << np.uint32(24)) | (neg.astype(np.uint32) << np.uint32(23)) | \
        frac.astype(np.uint32)
    word = np.where(over, np.where(neg, 0x7F800000, 0x7F7FFFFF), word)
    word = np.where(under, 0x80000000, word)
    out = np.where(finite_nonzero, word, out)
    out = np.where(np.isinf(v), np.where(v > 0, 0x7F7FFFFF, 0x7F800000), out)
    return out.astype(np.uint32)
