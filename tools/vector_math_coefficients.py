"""The polynomial coefficients of fmu_src/native/model/vector_math.c, fitted again.

    pip install mpmath && python tools/vector_math_coefficients.py

Each polynomial is a weighted least-squares fit at 300 Chebyshev nodes, in
50-digit arithmetic, to the relative error of the function it approximates:

* atan t = t + t³·P(t²) on |t| <= tan(π/8) (a little beyond, for the rounding
  of the reduction's comparisons), P of degree 10;
* sin r = r + r³·S(r²) and cos r = 1 − r²/2 + r⁴·C(r²) on |r| <= π/4, S and
  C of degree 5.

Near-minimax, as least squares at Chebyshev nodes are: the printed bound is
the largest relative error of the polynomial with its coefficients rounded to
doubles, over 3000 points of the interval, and lies far below 2⁻⁵³ ≈ 1.1e-16,
so that the kernels' error is the rounding of their last few operations.
"""

import mpmath as mp

mp.mp.dps = 50
NODES = 300
ATAN_END = mp.mpf("0.41422")  # tan(π/8) = 0.414213...
SIN_END = mp.pi / 4


def fit(function, weight, end, degree):
    """Coefficients (as doubles) of the degree-``degree`` polynomial in u on [0, end], least squares."""
    nodes = [end / 2 * (1 + mp.cos(mp.pi * (k + mp.mpf(1) / 2) / NODES)) for k in range(NODES)]
    nodes = [max(u, mp.mpf(10) ** -30) for u in nodes]
    matrix = mp.matrix(NODES, degree + 1)
    values = mp.matrix(NODES, 1)
    for row, u in enumerate(nodes):
        for column in range(degree + 1):
            matrix[row, column] = weight(u) * u**column
        values[row] = weight(u) * function(u)
    solution, _ = mp.qr_solve(matrix, values)
    return [float(solution[k]) for k in range(degree + 1)]


def evaluate(coefficients, u):
    total = mp.mpf(0)
    for c in reversed(coefficients):
        total = total * u + mp.mpf(c)
    return total


def worst(approximation, exact, end):
    return max(abs(approximation(x) / exact(x) - 1) for x in mp.linspace(mp.mpf(10) ** -6, end, 3000))


def main():
    root = mp.sqrt
    atan = fit(
        lambda u: (mp.atan(root(u)) - root(u)) / (u * root(u)),
        lambda u: u * root(u) / mp.atan(root(u)),
        ATAN_END**2,
        10,
    )
    sine = fit(
        lambda u: (mp.sin(root(u)) - root(u)) / (u * root(u)),
        lambda u: u * root(u) / mp.sin(root(u)),
        SIN_END**2 * mp.mpf("1.0001"),
        5,
    )
    cosine = fit(
        lambda u: (mp.cos(root(u)) - 1 + u / 2) / (u * u),
        lambda u: u * u / mp.cos(root(u)),
        SIN_END**2 * mp.mpf("1.0001"),
        5,
    )
    bounds = {
        "ATAN": worst(lambda t: t + t**3 * evaluate(atan, t * t), mp.atan, ATAN_END),
        "SIN": worst(lambda r: r + r**3 * evaluate(sine, r * r), mp.sin, SIN_END),
        "COS": worst(lambda r: 1 - r * r / 2 + r**4 * evaluate(cosine, r * r), mp.cos, SIN_END),
    }
    for name, coefficients in (("ATAN", atan), ("SIN", sine), ("COS", cosine)):
        print(f"/* relative error <= {mp.nstr(bounds[name], 2)} */")
        print(f"static const double {name}_COEFFICIENTS[] = {{{', '.join(repr(c) for c in coefficients)}}};")


if __name__ == "__main__":
    main()
