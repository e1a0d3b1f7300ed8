"""``orthogonal``: orthogonal-array sampling (W. Jarosz, A. Enayet, A. Kensler, C.
Kilpatrick, P. Christensen, "Orthogonal Array Sampling for Monte Carlo Rendering",
EGSR 2019; Mitsuba's ``src/samplers/orthogonal.cpp``).

The ``sample_count`` is rounded up to p^2 with p >= 2 prime (Mitsuba's rounding and
warning). An orthogonal array of strength t over p symbols has p^t rows; row i gives
dimension j the symbol ``A_ij``, and any t columns show every t-tuple of symbols once.
Strength 2 (the default) uses Bose's construction: ``i = (a0, a1)`` in base p, columns
``a0``, ``a1`` and ``a0 + m a1 mod p`` for m = 1..p-1, p + 1 columns in all. Other
strengths use Bush's: column j is the polynomial with the base-p digits of i as
coefficients, evaluated at j mod p (p columns). A draw of dimension j takes stratum
``sigma(A_ij)`` of p and, inside it, sub-stratum ``tau(B_ij)`` of p^(t-1), where B_ij is
a column orthogonal to A_ij (Bose) or the other digits of i (Bush): the p^t points are
stratified in every t-dimensional projection at p strata per axis, and into p^t strata
in each dimension (correlated multi-jittering in the OA's projections). The rows are
taken in a random order per (pixel, run of p^t indices, group of columns): dimensions
past the array's columns start a new, independently shuffled group. ``jitter`` (default
true) adds a uniform offset inside the sub-stratum. A 2D draw is two 1D draws, as in
Mitsuba.
"""
from __future__ import annotations

from gptrace.backend import Array2f, Float, UInt32, dr
from gptrace.registry import register

from .hashing import in_stratum, permute
from .sequence import SequenceSampler, round_sample_count


def is_prime(x: int) -> bool:
    return x >= 2 and all(x % i for i in range(2, int(x ** 0.5) + 1))


@register("sampler", "orthogonal")
class OrthogonalSampler(SequenceSampler):
    CONFIG = ("p", "strength", "rows", "columns", "use_jitter")

    def configure(self, props) -> None:
        self.use_jitter = props.bool("jitter", True)
        self.strength = props.int("strength", 2)
        if self.strength < 1:
            raise props.error(f"strength must be >= 1 (got {self.strength})")
        p = 2
        while p * p < self.sample_count or not is_prime(p):
            p += 1
        self.p = p
        round_sample_count(self, props, p * p,
                          "sample count should be the square of a prime number, rounding to")
        self.rows = p ** self.strength
        if self.rows >= 1 << 32:
            raise props.error(f"strength {self.strength} with {p} symbols needs {p}^"
                              f"{self.strength} rows, more than 2^32")
        self.columns = p + 1 if self.strength == 2 else p

    def symbols(self, row: UInt32, j: UInt32) -> tuple[UInt32, UInt32]:
        """(A_ij, B_ij): the stratum and sub-stratum symbols of column j of row i."""
        p = self.p
        if self.strength == 2:
            a0 = row // p
            a1 = row - a0 * p
            # Column j is a0 + m_j a1 with m_0 = 0, m_1 = "infinity" (the column a1) and
            # m_j = j - 1 after; its partner column (j xor 1) has another slope.
            k = j ^ 1

            def column(c):
                return dr.select(c == 1, a1, (a0 + dr.select(c == 0, 0, c - 1) * a1) % p)

            return column(j), column(k)
        # Bush: A_ij = sum_l d_l j^l mod p over the base-p digits d_l of the row; the
        # digits above d_0 are the sub-stratum (with d_0, they give the row back).
        value = dr.zeros(UInt32, dr.width(row))
        rest = row
        digits = []
        for _ in range(self.strength):
            digits.append(rest % p)
            rest = rest // p
        for digit in reversed(digits):
            value = (value * j + digit) % p
        return value, row // p

    def sample_1d(self, d: UInt32) -> Float:
        group = d // self.columns
        j = d - group * self.columns
        run = self.index // self.rows
        row = permute(self.index % self.rows, self.rows, self.dimension_seed(group, run, 0))
        a, b = self.symbols(row, j)
        sub = self.rows // self.p
        stratum = permute(a, self.p, self.dimension_seed(d, run, 1))
        sub_stratum = permute(b, sub, self.dimension_seed(d, run, 2))
        offset = self.jitter(d, 0) if self.use_jitter else Float(0.5)
        return in_stratum(stratum * sub + sub_stratum, offset, self.rows)

    def sample_2d(self, d: UInt32) -> Array2f:
        return Array2f(self.sample_1d(d), self.sample_1d(d + 1))
