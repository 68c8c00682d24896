"""Derive the polynomial coefficients of `kingpin_num::lanes` (atan, sin, cos, exp, ln).

Each function is reduced to a small interval, and the smooth remainder g(z) is approximated by a
least-squares Chebyshev fit (mpmath.chebyfit, 60 digits). The script prints the coefficients
(highest degree first, as Horner's scheme uses them) and the fit's maximum error relative to
the term's size. Run: python3 tools/lanes_coefficients.py
"""
import mpmath as mp

mp.mp.dps = 60

def fit(name, g, a, b, n):
    poly = mp.chebyfit(g, [a, b], n)
    xs = [a + (b - a) * mp.mpf(i) / 1000 for i in range(1001)]
    err = max(abs(mp.polyval(poly, x) - g(x)) / abs(g(x)) for x in xs)
    print(f"// {name}: degree {n - 1} on [{mp.nstr(a, 6)}, {mp.nstr(b, 6)}], max error {mp.nstr(err, 3)} relative")
    print(f"const {name}: [f64; {n}] = [")
    for c in poly:
        print(f"    {float(c)!r},")
    print("];")

t = mp.tan(mp.pi / 8)
# atan(r) = r + r z g(z), z = r^2, |r| <= tan(pi/8)
fit("ATAN", lambda z: (mp.atan(mp.sqrt(z)) - mp.sqrt(z)) / (z * mp.sqrt(z)) if z > 0 else mp.mpf(-1) / 3, mp.mpf(0), t * t, 12)
q = mp.pi / 4
# sin(r) = r + r z g(z), |r| <= pi/4
fit("SIN", lambda z: (mp.sin(mp.sqrt(z)) - mp.sqrt(z)) / (z * mp.sqrt(z)) if z > 0 else mp.mpf(-1) / 6, mp.mpf(0), q * q, 6)
# cos(r) = 1 - z/2 + z^2 g(z)
fit("COS", lambda z: (mp.cos(mp.sqrt(z)) - 1 + z / 2) / (z * z) if z > 0 else mp.mpf(1) / 24, mp.mpf(0), q * q, 6)
h = mp.log(2) / 2
# exp(r) = 1 + r + r^2/2 + r^3 g(r), |r| <= ln(2)/2
fit("EXP", lambda r: (mp.exp(r) - 1 - r - r * r / 2) / (r ** 3) if r != 0 else mp.mpf(1) / 6, -h, h, 10)
s = (mp.sqrt(2) - 1) / (mp.sqrt(2) + 1)
# ln(m) = 2 s + s z g(z), s = (m - 1)/(m + 1), z = s^2
fit("LN", lambda z: (2 * mp.atanh(mp.sqrt(z)) - 2 * mp.sqrt(z)) / (z * mp.sqrt(z)) if z > 0 else mp.mpf(2) / 3, mp.mpf(0), s * s, 7)

# Cody-Waite splits: pi/2 and ln 2 as sums of doubles whose leading parts have trailing zero bits
def split(x, bits):
    parts = []
    r = x
    for b in bits:
        m, e = mp.frexp(r)
        hi = mp.ldexp(mp.floor(mp.ldexp(m, b)), e - b)
        parts.append(float(hi))
        r = r - mp.mpf(float(hi))
    parts.append(float(r))
    return parts
print("PIO2 =", split(mp.pi / 2, [33, 33]))
print("LN2 =", split(mp.log(2), [32]))
print("FRAC_2_PI =", repr(float(2 / mp.pi)), "FRAC_1_LN2 =", repr(float(1 / mp.log(2))))
print("TAN_PI_8 =", repr(float(t)), "TAN_3PI_8 =", repr(float(mp.tan(3 * mp.pi / 8))))
print("PI_4 =", split(mp.pi / 4, [53]), "PI_2 =", split(mp.pi / 2, [53]))
