"""Faithful ports of the paper's N88-BASIC programs 資料1 WROCKET.BAS and 資料2 GROCKET.BAS.

``wrocket(**overrides)`` and ``grocket(**overrides)`` run the programs and return a
:class:`rocketbook.models.flight.Flight`; ``wrocket_run``/``grocket_run`` return the whole run
(:class:`Run`: everything the program PRINTs, which rule stopped each loop, the interpreter's
messages); ``wrocket_table``/``grocket_table`` return the printout (:class:`Printout`), thinned
with ``every=``.

These are ports *of the programs*, line by line, not of the book's derivation: the formulas are
re-typed from the listings on purpose (nothing here imports ``rocketbook.generated``), with the
listings' constants, step, two-pass scheme, stopping rules and apex formula.  Each statement
carries the number of the listing line it ports.  The repaired listings are ``WROCKET_BAS`` and
``GROCKET_BAS``; every repair of the machine transcription is in ``REPAIRS``.

The scheme of both programs
---------------------------
*Pass 1* integrates the vessel (x(t) for the water rocket, (P, ρ)(t) for the gas rocket) by RK4
with Δt = .0002 while the program's WHILE condition holds, storing the state at every step in
arrays (the state is stored at the top of the loop, *before* the step, so the first state that
fails the WHILE test is never stored).  Then ``TT=T-DT`` (the time of the last stored state) and
``IF TT/DT MOD 2<>0 THEN TT=TT-DT`` (make it an even number of steps).  *Pass 2* integrates the
rocket's velocity and height by RK4 with step 2Δt, taking the forcing from the stored states at
the start (N), middle (N+1, used by both K2 and K3) and end (N+2) of each double step; it stops
when the next double step would read past the stored data (an unset array element is 0) or at
``T>TT``.  The burnout is the state where pass 2 stops; the apex is T+VR/9.8, XR+VR²/19.6.

Consequence (see the tests): pass 1 and pass 2 are 4th order, but the burn is cut at the last
*even* stored step: the true end of the burn t* (x = L, or P = PA + 200) rounded *down* to a
multiple of 2Δt, so 0 to 2Δt early.  The burnout time, velocity and apex therefore converge
only to first order in Δt, with a coefficient that jumps with the phase of t* in the 2Δt grid
(for WROCKET: lag/2Δt = 0.75, 0.51, 0.018 at Δt = 2e-4, 1e-4, 5e-5).  With that lag removed
(comparing at the port's own burnout time) the error is O(Δt⁴).

BASIC semantics kept (and why)
------------------------------
- Precision: N88-BASIC variables without a type suffix are single precision (4 bytes, 24-bit
  mantissa), and so are the constants (``100000!``, ``.0002``).  ``precision="single"`` (the
  default) computes every statement in IEEE float32 (``numpy.float32``) as a stand-in; the
  interpreter's own rounding of SQR and ^ (Microsoft binary format) is not reproduced bit for
  bit.  ``precision="double"`` runs the same statements in float64 (used for convergence
  studies, where float32 round-off would blur the discretisation error at tiny Δt).
- Array subscripts: ``N=T/(DT/2)`` is a floating value (T is a sum of 2Δt's, e.g.
  899.99994); Microsoft BASICs, N88-BASIC among them, convert a non-integer subscript to an
  integer by *rounding* (as CINT does), not truncation.  The port rounds (half away from zero).
  With truncation pass 2 would sometimes read odd indices, i.e. the wrong times.
  ``Run.inexact_subscripts`` counts the double steps at which N was not an exact integer.
- ``TT/DT MOD 2``: MOD binds looser than ``/``; Microsoft BASIC's MOD rounds both operands to
  integers first (and stops with "Overflow" outside -32768..32767: the port does the same).
- ``DIM X(5000)`` / ``DIM R(1000)``: elements 0..5000 (0..1000), all 0 until set, which is what
  ``IF X(N+2)=0`` relies on; a subscript past the DIM stops the program with "Subscript out of
  range" (the port raises :class:`BasicError`; pass ``dim=None`` for arrays as large as
  needed, or a larger ``dim=``).
- ``SQR`` of a negative number stops with "Illegal function call" (e.g. a water rocket whose
  air reaches PA before the water is gone): the port raises :class:`BasicError`.
- GROCKET line 820 divides by the unset ``P(N+2)`` = 0 to detect the end of the stored data.
  In the GW-BASIC family a division by zero prints "Division by zero", supplies machine
  infinity and continues: then 1-∞^((H-1)/H) <= 0 and the program jumps to 920, evidently the
  author's intent.  The port does that and records the message in ``Run.messages``.  (N88-BASIC
  is reported to stop at a division by zero instead; then the apex line 920 would be printed
  only when the ``WHILE (T<=TT)`` test ends the loop first, which depends on round-off in
  T and TT; ``Run.pass2_end`` says which rule ended the port's loop.)
- ``STOP`` (WROCKET 630, GROCKET 510, 730) halts until the user types CONT; the port continues
  as after CONT.  Line 150 (screen set-up) and the PRINT of headers have no numerical effect.
- BASIC variables start at 0 (``I`` in ``X(I)=X`` on the first pass).

Cross-check: ``tests/test_pcbasic.py`` runs the repaired listings at their defaults in PC-BASIC
2.0.8 (PyPI ``pcbasic``, needed only by that test), an emulator of the GW-BASIC family, which
computes in Microsoft-binary-format single precision: :func:`run_in_pcbasic` runs the listing as
:func:`pcbasic_listing` makes it (comments, the Japanese text and line 150 removed, PRINT to a
file, each STOP continued with CONT).  The test compares every field of every printed row with
the port's printout.  Every table has the same number of rows in both (WROCKET: 884 in pass 1,
441 in pass 2, the apex line, 40 in the coast; GROCKET: 273, 136, the apex line), and the apex
lines and WROCKET's coast agree digit for digit.  Rows with every field identical: WROCKET 871
of 884 and 428 of 441, GROCKET 215 of 273 and 135 of 136.  Every other field differs by one
unit of the last printed digit, for one of two reasons.  The arithmetic: 10 fields of
WROCKET's pass 1 (P 9 times, A once) and 58 P fields of GROCKET's pass 1, whose ``P=######``
prints 6 of single precision's ~7 digits (printed exactly with MKS$, GROCKET's P in PC-BASIC
was 0 to 37 float32 ulps below the port's).  The printing: PC-BASIC's PRINT USING prints a
number smaller than one unit of the field's last digit as 0 (``PRINT USING "#.###";.0006``
gives 0.000, the port 0.001): WROCKET's t 4 times and XR 12 times, GROCKET's XR once.  The test
bounds the count of one-unit fields in each table; it takes about 25 s.

Overrides are the programs' variable names in lowercase; the defaults are the listings' values.
Literal constants inside formulas (9.8, 19.6, 300, .4, 8.31, 2.5, .528, 100000!, 200, .0002) are
part of the program and are not overridable: e.g. WROCKET prints the temperature as
``300*(X0/X)^.4`` whatever ``t0``/``h`` are, and GROCKET switches branch at ``.528*P>=100000!``
whatever ``pa`` is.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from rocketbook.models.flight import Event, Flight

__all__ = ["wrocket", "wrocket_apex", "grocket", "wrocket_run", "grocket_run", "wrocket_table", "grocket_table",
           "Run", "Printout", "Table", "BasicError", "print_using", "side_by_side", "WROCKET_BAS",
           "GROCKET_BAS", "REPAIRS", "WROCKET_DEFAULTS", "GROCKET_DEFAULTS", "pcbasic_listing",
           "run_in_pcbasic", "pcbasic_cache_dir"]

WROCKET_DEFAULTS = dict(s=.00031 / 2, s1=.0064, p0=200000.0, pa=100000.0, m0=.06, l=.25, x0=.2,
                        h=1.4, row=1000.0, t0=300.0, dt=.0002, dim=5000, precision="single")
"""WROCKET.BAS lines 170-260, 300 (DIM X(5000!)) and 310 (DT=.0002).  ``t0`` (line 260) is
set by the program but never used."""

GROCKET_DEFAULTS = dict(s=.00031 / 2, v0=.0064 * .25, h=1.4, m0=.06, pa=100000.0, p0=300000.0,
                        t0=300.0, ma=29 * .001, cv=8.31 * 5 / 2, dt=.0002, dim=1000,
                        precision="single")
"""GROCKET.BAS lines 170-250, 340 (DIM R(1000) ...) and 360 (DT=.0002); R0 (line 260) is
derived.  ``cv`` enters only the internal-energy term of FNB; the factor R/C_V is the literal
1/2.5 in FNB."""

_MAX_STEPS = 10_000_000     # with dim=None, a guard against a loop that never ends


class BasicError(RuntimeError):
    """An error at which the N88-BASIC interpreter would stop the program."""

    def __init__(self, message: str, line: int, hint: str = ""):
        self.message, self.line = message, line
        super().__init__(f"{message} in {line}" + (f" ({hint})" if hint else ""))


class _Basic:
    """The few interpreter semantics the listings rely on."""

    def __init__(self, precision: str):
        if precision not in ("single", "double"):
            raise ValueError(f"precision must be 'single' or 'double', got {precision!r}")
        self.num = np.float32 if precision == "single" else np.float64
        self.messages: list[str] = []
        self.inexact_subscripts = 0         # N=T/(DT/2) not an exact integer
        self.low_subscripts = 0             # ... and below it (truncation would be off by one)

    def note_subscript(self, n):
        if n != round(float(n)):
            self.inexact_subscripts += 1
            self.low_subscripts += int(n < round(float(n)))

    def sqr(self, v, line):
        """SQR: "Illegal function call" for a negative argument."""
        if not v >= 0:
            raise BasicError("Illegal function call", line, f"SQR of {float(v):.6g}")
        return np.sqrt(v)

    def div(self, a, b, line):
        """a/b; a division by zero prints "Division by zero" and gives machine infinity."""
        if b == 0:
            self.messages.append(f"Division by zero in {line}")
            return self.num(math.copysign(np.inf, float(a)))
        return a / b

    @staticmethod
    def cint(v, line, limit: bool = True) -> int:
        """A number used where BASIC needs an integer: rounded, half away from zero; outside
        -32768..32767 "Overflow" (unless ``limit`` is False)."""
        v = float(v)
        n = int(math.floor(abs(v) + 0.5)) * (1 if v >= 0 else -1)
        if limit and not -32768 <= n <= 32767:
            raise BasicError("Overflow", line, f"{v:.6g} is outside the integer range")
        return n

    def mod(self, a, b, line) -> int:
        """a MOD b: both operands rounded to integers; the result has the sign of a."""
        ia, ib = self.cint(a, line), self.cint(b, line)
        if ib == 0:
            raise BasicError("Division by zero", line)
        return int(math.fmod(ia, ib))

    def array(self, dim, line):
        return _Array(self, dim, line)


class _Array:
    """A one-dimensional BASIC array DIM A(dim): elements 0..dim, initially 0.

    ``dim=None``: as large as needed (reading past what was set gives 0), without BASIC's
    integer range for subscripts.  Subscripts are rounded to integers (``_Basic.cint``)."""

    def __init__(self, basic: _Basic, dim, line):
        self.basic, self.dim, self.line = basic, dim, line
        self.data: list = [basic.num(0)] * (dim + 1 if dim is not None else 0)

    def _index(self, subscript, line):
        k = self.basic.cint(subscript, line, limit=self.dim is not None)
        if k < 0 or (self.dim is not None and k > self.dim):
            raise BasicError("Subscript out of range", line,
                             f"subscript {k} of an array DIM'd ({self.dim}) in line {self.line};"
                             " pass a larger dim= (or dim=None)")
        return k

    def get(self, subscript, line):
        k = self._index(subscript, line)
        return self.data[k] if k < len(self.data) else self.basic.num(0)

    def set(self, subscript, value, line):
        k = self._index(subscript, line)
        if k >= len(self.data):
            if k > _MAX_STEPS:
                raise BasicError("Out of memory", line, "the loop does not end")
            self.data.extend([self.basic.num(0)] * (k + 1 - len(self.data)))
        self.data[k] = value


# --- the programs ------------------------------------------------------------------------------
# Each function below is the listing, statement by statement; the comment before a statement is
# the listing line (repaired, see REPAIRS).  BASIC arrays and scalars share names (X and X()),
# Python cannot: the array X() is X_ (read X_.get(i, line), write X_.set(i, value, line)).
# Every name holds a number of the chosen precision (f = numpy.float32 for "single").

def _wrocket_program(s, s1, p0, pa, m0, l, x0, h, row, t0, dt, dim, precision):
    """WROCKET.BAS, statement by statement (the comments give the listing lines; the repairs
    of the transcription are in REPAIRS).  Returns what it printed and stored."""
    B = _Basic(precision)
    f = B.num
    # 170 S=.00031/2 / 180 S1=.0064 / 190 P0=200000! / 200 PA=100000! / 210 M0=.06 / 220 L=.25
    # 230 X0=.2 / 240 H=1.4 / 250 ROW=1000 / 260 T0=300   (the defaults; overrides replace them)
    S, S1, P0, PA, M0, L, X0, H, ROW, T0 = (f(v) for v in (s, s1, p0, pa, m0, l, x0, h, row, t0))

    # 270 DEF FNA(X)=S/S1*SQR( 2/ROW*( P0*(X0/X)^H-PA ) )           dx/dt, (2-2')
    def FNA(X):
        return S / S1 * B.sqr(2 / ROW * (P0 * (X0 / X) ** H - PA), 270)

    # 280 DEF FNB(X)=2*S*(P0*( X0/X )^H-PA)/(M0+ROW*S1*(L-X))-9.8   'rocket's acceleration (3-1')
    def FNB(X):
        return 2 * S * (P0 * (X0 / X) ** H - PA) / (M0 + ROW * S1 * (L - X)) - f(9.8)

    # 300 T=0 :X=X0:DIM X(5000!)
    T = f(0); X = X0; X_ = B.array(dim, 300)
    I = 0                                   # unset variables are 0
    # 310 DT=.0002
    DT = f(dt)
    # 320, 330 PRINT the column captions and units
    printed = []                            # the rows line 370 prints
    # 340 WHILE ( X<=L )
    while X <= L:
        # 350 V=S1/S*FNA(X) :P=P0*( X0/X )^H :F=ROW*S*V^2 :M=M0+ROW*S1*(L-X) :A=F/M-9.8
        V = S1 / S * FNA(X); P = P0 * (X0 / X) ** H; F = ROW * S * V ** 2
        M = M0 + ROW * S1 * (L - X); A = F / M - f(9.8)
        # 360 X(I)=X
        X_.set(I, X, 360)
        # 370 PRINT USING "t=#.### x=#.### ...";T,X,V,P,F,M,A,300*(X0/X)^.4,(P-PA)*S*V,PA*S*V
        printed.append((T, X, V, P, F, M, A, f(300) * (X0 / X) ** f(.4), (P - PA) * S * V,
                        PA * S * V))
        # 390 K1=DT*FNA(X)
        K1 = DT * FNA(X)
        # 400 K2=DT*FNA(X+K1/2)
        K2 = DT * FNA(X + K1 / 2)
        # 410 K3=DT*FNA(X+K2/2)
        K3 = DT * FNA(X + K2 / 2)
        # 420 K4=DT*FNA(X+K3)
        K4 = DT * FNA(X + K3)
        # 430 K=( K1+2*(K2+K3)+K4 )/6
        K = (K1 + 2 * (K2 + K3) + K4) / 6
        # 440 T=T+DT: X=X+K
        T = T + DT; X = X + K
        # 450 I=I+1
        I = I + 1
        if dim is None and I > _MAX_STEPS:
            raise BasicError("Out of memory", 360, "pass 1 does not end")
    # 460 WEND :TT=T-DT:IF TT/DT MOD 2<>0 THEN TT=TT-DT
    TT = T - DT
    if B.mod(TT / DT, 2, 460) != 0:
        TT = TT - DT
    stored = I                              # X(0) .. X(I-1) are set
    pass1_exit = dict(T=T, X=X)             # the first state that failed WHILE ( X<=L )
    # 480 T=0:XR=0:VR=0:DT=DT*2
    T = f(0); XR = f(0); VR = f(0); DT = DT * 2
    # 490, 500 PRINT the captions and units of the flight table
    flight_rows = []                        # the rows line 530 prints
    # 510 WHILE (T<=TT)
    pass2_end = "510 WHILE (T<=TT)"
    while T <= TT:
        # 520 N=T/(DT/2) : IF X(N+2)=0 THEN 620
        N = T / (DT / 2)
        B.note_subscript(N)
        if X_.get(N + 2, 520) == 0:
            pass2_end = "520 IF X(N+2)=0 THEN 620"
            break
        # 530 PRINT USING "t=#.### VR=###.## XR=###.## ";T,VR,XR
        flight_rows.append((T, VR, XR))
        # 540 K1=DT*FNB( X(N) ) :L1=DT*VR
        K1 = DT * FNB(X_.get(N, 540)); L1 = DT * VR
        # 550 K2=DT*FNB(X(N+1)) :L2=DT*(VR+K1/2)
        K2 = DT * FNB(X_.get(N + 1, 550)); L2 = DT * (VR + K1 / 2)
        # 560 K3=DT*FNB(X(N+1)) :L3=DT*(VR+K2/2)
        K3 = DT * FNB(X_.get(N + 1, 560)); L3 = DT * (VR + K2 / 2)
        # 570 K4=DT*FNB(X(N+2)) :L4=DT*(VR+K3)
        K4 = DT * FNB(X_.get(N + 2, 570)); L4 = DT * (VR + K3)
        # 580 K=(K1+2*K2+2*K3+K4)/6 :LL=(L1+2*L2+2*L3+L4)/6
        K = (K1 + 2 * K2 + 2 * K3 + K4) / 6; LL = (L1 + 2 * L2 + 2 * L3 + L4) / 6
        # 590 VR=VR+K:XR=XR+LL
        VR = VR + K; XR = XR + LL
        # 600 T=T+DT
        T = T + DT
    # 610 WEND
    burnout = (T, XR, VR)
    # 620 PRINT USING "最高点の時間###.##秒 水の割合###% 最高点の高さ###.#m";
    #                  T+VR/9.8,(L-X0)/L*100,XR+VR^2/19.6
    apex = (T + VR / f(9.8), (L - X0) / L * 100, XR + VR ** 2 / f(19.6))
    # 630 STOP   (a pause: the user types CONT to see the coast)
    # 650 FOR T=TT TO 2.5 STEP .05
    coast_rows = []
    T = TT
    while T <= f(2.5):
        # 660 V=VR-9.8*(T-TT):X=XR+VR*(T-TT)-.5*9.8*(T-TT)^2
        V = VR - f(9.8) * (T - TT); X = XR + VR * (T - TT) - f(.5) * f(9.8) * (T - TT) ** 2
        # 670 PRINT USING "t=#.### VR=##.## XR=##.##";T,V,X
        coast_rows.append((T, V, X))
        # 680 IF V<0 THEN 700
        if V < 0:
            break
        # 690 NEXT T
        T = T + f(.05)
    # 700 END
    return dict(printed=printed, stored=stored, TT=TT, flight_rows=flight_rows,
                burnout=burnout, apex=apex, coast_rows=coast_rows, pass2_end=pass2_end,
                X_=X_, FNB=FNB, messages=tuple(B.messages), pass1_exit=pass1_exit,
                inexact_subscripts=B.inexact_subscripts, low_subscripts=B.low_subscripts,
                variables=dict(S=S, S1=S1, P0=P0, PA=PA, M0=M0, L=L, X0=X0, H=H, ROW=ROW, T0=T0,
                               DT=DT / 2))


def _grocket_program(s, v0, h, m0, pa, p0, t0, ma, cv, dt, dim, precision):
    """GROCKET.BAS, statement by statement (the comments give the listing lines; the repairs
    of the transcription are in REPAIRS).  Returns what it printed and stored."""
    B = _Basic(precision)
    f = B.num
    # 170 S=.00031/2 / 180 V0=.0064*.25 / 190 H=1.4 / 200 M0=.06 / 210 PA=100000!
    # 220 P0=300000! / 230 T0=300 / 240 MA=29*.001 / 250 CV=8.31*5/2   (overrides replace them)
    S, V0, H, M0, PA, P0, T0, MA, CV = (f(v) for v in (s, v0, h, m0, pa, p0, t0, ma, cv))
    # 260 R0=MA*P0/(8.31*T0)                    'initial density of the gas
    R0 = MA * P0 / (f(8.31) * T0)

    # 270 DEF FNR(P,R)=R*(2/(H+1))^(1/(H-1))     exit density ρ' = ρ*, (6-3)
    def FNR(P, R):
        return R * (2 / (H + 1)) ** (1 / (H - 1))

    # 280 DEF FNV(P,R)=SQR( 2*H*P/(R*(1+H)) )     exit speed v = c*, (6-2)
    def FNV(P, R):
        return B.sqr(2 * H * P / (R * (1 + H)), 280)

    # 290 DEF FNA(P,R)=-(S/V0)*FNR(P,R)*FNV(P,R)  dρ/dt, (5-3)
    def FNA(P, R):
        return -(S / V0) * FNR(P, R) * FNV(P, R)

    # 300 DEF FNT(P,R)=MA*P/(R*8.31)*2/(H+1)      ' T' = T*, (6-4)
    def FNT(P, R):
        return MA * P / (R * f(8.31)) * 2 / (H + 1)

    # 310 DEF FNB(P,R)=-S/(2.5*V0)*( FNR(P,R)*FNV(P,R)*CV*FNT(P,R)/MA
    #                               +.5*FNR(P,R)*FNV(P,R)^3+PA*FNV(P,R))      dP/dt, (5-5)
    def FNB(P, R):
        return -S / (f(2.5) * V0) * (FNR(P, R) * FNV(P, R) * CV * FNT(P, R) / MA
                                     + f(.5) * FNR(P, R) * FNV(P, R) ** 3 + PA * FNV(P, R))

    # 320 'DEF FNC(P,R)=FNR(P,R)*S*FNV(P,R)^2/(M0+R*V0)   (a comment)
    # 340 T=0 :DIM R(1000):DIM P(1000):DIM V(1000):DIM RR(1000)
    T = f(0); R_ = B.array(dim, 340); P_ = B.array(dim, 340); V_ = B.array(dim, 340)
    RR_ = B.array(dim, 340)
    I = 0                                   # unset variables are 0
    # 350 P=P0:R=R0
    P = P0; R = R0
    # 360 DT=.0002
    DT = f(dt)
    # 370, 380 PRINT the column captions and units
    printed = []                            # the rows lines 400 and 630 print
    choked = []                             # which loop printed the row
    # 390 WHILE ( .528*P>=100000! )
    while f(.528) * P >= f(100000):
        # 400 PRINT USING "t=#.#### R=#.## R'=#.## P=###### V=### ONDO=### ONSOKU=###
        #     HONDO=### KYON=###";T,R,FNR(P,R),P,FNV(P,R),MA*P/(R*8.31),SQR(H*P/R),FNT(P,R),
        #     SQR(H*8.31*FNT(P,R)/MA)
        printed.append((T, R, FNR(P, R), P, FNV(P, R), MA * P / (R * f(8.31)),
                        B.sqr(H * P / R, 400), FNT(P, R),
                        B.sqr(H * f(8.31) * FNT(P, R) / MA, 400)))
        choked.append(True)
        # 410 P(I)=P:R(I)=R:V(I)=FNV(P,R):RR(I)=FNR(P,R)
        P_.set(I, P, 410); R_.set(I, R, 410); V_.set(I, FNV(P, R), 410)
        RR_.set(I, FNR(P, R), 410)
        # 420 K1=DT*FNA(P,R)                :L1=DT*FNB(P,R)
        K1 = DT * FNA(P, R); L1 = DT * FNB(P, R)
        # 430 K2=DT*FNA(P+L1/2,R+K1/2):L2=DT*FNB(P+L1/2,R+K1/2)
        K2 = DT * FNA(P + L1 / 2, R + K1 / 2); L2 = DT * FNB(P + L1 / 2, R + K1 / 2)
        # 440 K3=DT*FNA(P+L2/2,R+K2/2):L3=DT*FNB(P+L2/2,R+K2/2)
        K3 = DT * FNA(P + L2 / 2, R + K2 / 2); L3 = DT * FNB(P + L2 / 2, R + K2 / 2)
        # 450 K4=DT*FNA(P+L3,R+K3)          :L4=DT*FNB(P+L3,R+K3)
        K4 = DT * FNA(P + L3, R + K3); L4 = DT * FNB(P + L3, R + K3)
        # 460 K=(K1+2*K2+2*K3+K4)/6 :L=(L1+2*L2+2*L3+L4)/6
        K = (K1 + 2 * K2 + 2 * K3 + K4) / 6; L = (L1 + 2 * L2 + 2 * L3 + L4) / 6
        # 470 R=R+K: P=P+L
        R = R + K; P = P + L
        # 480 T=T+DT : I=I+1
        T = T + DT; I = I + 1
    # 490 WEND / 500 PRINT / 510 STOP   (a pause: the user types CONT)
    choked_steps = I

    # 530 DEF FNR(P,R)=R*(PA/P)^(1/H)                     ρ' = ρ(PA/P)^(1/γ), (5-2)
    def FNR(P, R):
        return R * (PA / P) ** (1 / H)

    # 540 DEF FNV(P,R)=SQR( 2*H/(H-1)*(P/R)*(1-(PA/P)^((H-1)/H) ) )          (5-1')
    def FNV(P, R):
        return B.sqr(2 * H / (H - 1) * (P / R) * (1 - (PA / P) ** ((H - 1) / H)), 540)

    # 550 DEF FNA(P,R)=-(S/V0)*FNR(P,R)*FNV(P,R)
    def FNA(P, R):
        return -(S / V0) * FNR(P, R) * FNV(P, R)

    # 560 DEF FNT(P,R)=MA*P/(R*8.31)*( 1-(H-1)/2*FNV(P,R)^2*R/(H*P) )        T', (5-6)
    def FNT(P, R):
        return MA * P / (R * f(8.31)) * (1 - (H - 1) / 2 * FNV(P, R) ** 2 * R / (H * P))

    # 570 DEF FNB(P,R)=-S/(2.5*V0)*( FNR(P,R)*FNV(P,R)*CV*FNT(P,R)/MA
    #                               +.5*FNR(P,R)*FNV(P,R)^3+PA*FNV(P,R))
    def FNB(P, R):
        return -S / (f(2.5) * V0) * (FNR(P, R) * FNV(P, R) * CV * FNT(P, R) / MA
                                     + f(.5) * FNR(P, R) * FNV(P, R) ** 3 + PA * FNV(P, R))

    # 580 DEF FNC(R,RR,V)=RR*S*V^2/(M0+R*V0)-9.8            rocket's acceleration (6-1')
    def FNC(R, RR, V):
        return RR * S * V ** 2 / (M0 + R * V0) - f(9.8)

    # 600 WHILE ( P>PA+200)
    pass1_end = "600 WHILE ( P>PA+200)"
    while P > PA + 200:
        # 610 'PRINT 1-(PA/P)^( (H-1)/H )
        # 620 IF 1-(PA/P)^( (H-1)/H ) <=.0002 THEN 730
        if 1 - (PA / P) ** ((H - 1) / H) <= f(.0002):
            pass1_end = "620 IF 1-(PA/P)^((H-1)/H)<=.0002 THEN 730"
            break
        # 630 PRINT USING (as line 400)
        printed.append((T, R, FNR(P, R), P, FNV(P, R), MA * P / (R * f(8.31)),
                        B.sqr(H * P / R, 630), FNT(P, R),
                        B.sqr(H * f(8.31) * FNT(P, R) / MA, 630)))
        choked.append(False)
        # 640 P(I)=P:R(I)=R:V(I)=FNV(P,R):RR(I)=FNR(P,R)
        P_.set(I, P, 640); R_.set(I, R, 640); V_.set(I, FNV(P, R), 640)
        RR_.set(I, FNR(P, R), 640)
        # 650 K1=DT*FNA(P,R)                :L1=DT*FNB(P,R)
        K1 = DT * FNA(P, R); L1 = DT * FNB(P, R)
        # 660 K2=DT*FNA(P+L1/2,R+K1/2):L2=DT*FNB(P+L1/2,R+K1/2)
        K2 = DT * FNA(P + L1 / 2, R + K1 / 2); L2 = DT * FNB(P + L1 / 2, R + K1 / 2)
        # 670 K3=DT*FNA(P+L2/2,R+K2/2):L3=DT*FNB(P+L2/2,R+K2/2)
        K3 = DT * FNA(P + L2 / 2, R + K2 / 2); L3 = DT * FNB(P + L2 / 2, R + K2 / 2)
        # 680 K4=DT*FNA(P+L3,R+K3)          :L4=DT*FNB(P+L3,R+K3)
        K4 = DT * FNA(P + L3, R + K3); L4 = DT * FNB(P + L3, R + K3)
        # 690 K=(K1+2*K2+2*K3+K4)/6 :L=(L1+2*L2+2*L3+L4)/6
        K = (K1 + 2 * K2 + 2 * K3 + K4) / 6; L = (L1 + 2 * L2 + 2 * L3 + L4) / 6
        # 700 R=R+K: P=P+L
        R = R + K; P = P + L
        # 710 T=T+DT : I=I+1
        T = T + DT; I = I + 1
        if dim is None and I > _MAX_STEPS:
            raise BasicError("Out of memory", 640, "pass 1 does not end")
    # 720 WEND / 730 STOP   (a pause)
    stored = I                              # P(0) .. P(I-1) are set
    pass1_exit = dict(T=T, P=P, R=R)        # the state that ended the second loop
    # 740 TT=T-DT: IF TT/DT MOD 2<>0 THEN TT=TT-DT
    TT = T - DT
    if B.mod(TT / DT, 2, 740) != 0:
        TT = TT - DT
    # 760 T=0:XR=0 :VR=0 :DT=2*DT
    T = f(0); XR = f(0); VR = f(0); DT = 2 * DT
    # 770-790 PRINT the captions and units of the flight table
    flight_rows = []                        # the rows line 830 prints
    # 800 WHILE (T<=TT)
    pass2_end = "800 WHILE (T<=TT)"
    while T <= TT:
        # 810 N=T/(DT/2)
        N = T / (DT / 2)
        B.note_subscript(N)
        # 820 IF 1-(PA/P(N+2))^((H-1)/H) <=0 THEN 920
        if 1 - B.div(PA, P_.get(N + 2, 820), 820) ** ((H - 1) / H) <= 0:
            pass2_end = "820 IF 1-(PA/P(N+2))^((H-1)/H)<=0 THEN 920"
            break
        # 830 PRINT USING "t=#.#### VR=###.# XR=###.###";T,VR,XR
        flight_rows.append((T, VR, XR))
        # 840 K1=DT*FNC(R(N),RR(N),V(N)): L1=DT*VR
        K1 = DT * FNC(R_.get(N, 840), RR_.get(N, 840), V_.get(N, 840)); L1 = DT * VR
        # 850 K2=DT*FNC( R(N+1),RR(N+1),V(N+1) ) :L2=DT*(VR+K1/2)
        K2 = DT * FNC(R_.get(N + 1, 850), RR_.get(N + 1, 850), V_.get(N + 1, 850))
        L2 = DT * (VR + K1 / 2)
        # 860 K3=DT*FNC( R(N+1), RR(N+1), V(N+1) ) :L3=DT*(VR+K2/2)
        K3 = DT * FNC(R_.get(N + 1, 860), RR_.get(N + 1, 860), V_.get(N + 1, 860))
        L3 = DT * (VR + K2 / 2)
        # 870 K4=DT*FNC( R(N+2), RR(N+2), V(N+2) ) :L4=DT*(VR+K3)
        K4 = DT * FNC(R_.get(N + 2, 870), RR_.get(N + 2, 870), V_.get(N + 2, 870))
        L4 = DT * (VR + K3)
        # 880 KK=(K1+2*K2+2*K3+K4)/6 : LL=(L1+2*L2+2*L3+L4)/6
        KK = (K1 + 2 * K2 + 2 * K3 + K4) / 6; LL = (L1 + 2 * L2 + 2 * L3 + L4) / 6
        # 890 VR=VR+KK:XR=XR+LL
        VR = VR + KK; XR = XR + LL
        # 900 T=T+DT
        T = T + DT
    # 910 WEND
    burnout = (T, XR, VR)
    # 920 PRINT USING "最高点の時間##.##秒 最高点の高さ###.#m";T+VR/9.8,XR+VR^2/19.6
    apex = (T + VR / f(9.8), XR + VR ** 2 / f(19.6))
    # 930 END
    return dict(printed=printed, choked=choked, choked_steps=choked_steps, stored=stored, TT=TT,
                flight_rows=flight_rows, burnout=burnout, apex=apex, pass1_end=pass1_end,
                pass2_end=pass2_end, FNC=FNC, arrays=(R_, RR_, V_, P_),
                messages=tuple(B.messages), inexact_subscripts=B.inexact_subscripts,
                low_subscripts=B.low_subscripts, pass1_exit=pass1_exit,
                variables=dict(S=S, V0=V0, H=H, M0=M0, PA=PA, P0=P0, T0=T0, MA=MA, CV=CV, R0=R0,
                               DT=DT / 2))


# --- PRINT USING, tables, runs ----------------------------------------------------------------

def _fields(fmt: str):
    """Split a PRINT USING format into literal text and numeric fields (#, ##.##, ...)."""
    parts, i = [], 0
    while i < len(fmt):
        j = i
        if fmt[i] == "#" or (fmt[i] == "." and i + 1 < len(fmt) and fmt[i + 1] == "#"):
            while j < len(fmt) and fmt[j] == "#":
                j += 1
            if j < len(fmt) and fmt[j] == "." and "." not in fmt[i:j]:
                j += 1
                while j < len(fmt) and fmt[j] == "#":
                    j += 1
            field_ = fmt[i:j]
            parts.append(("field", field_))
            i = j
        else:
            while j < len(fmt) and not (fmt[j] == "#" or (fmt[j] == "." and j + 1 < len(fmt)
                                                           and fmt[j + 1] == "#")):
                j += 1
            parts.append(("text", fmt[i:j]))
            i = j
    return parts


def _format_field(spec: str, value) -> str:
    """One numeric field: rounded to the field's decimals, right-aligned; a number too wide
    for the field is printed whole with a leading % (as BASIC does)."""
    width = len(spec)
    decimals = len(spec) - spec.index(".") - 1 if "." in spec else 0
    s = f"{float(value):.{decimals}f}"
    if s.startswith("-0.") and len(s) > width:
        s = "-" + s[2:]
    if s.startswith("0.") and len(s) > width:
        s = s[1:]
    if len(s) > width:
        return "%" + s
    return s.rjust(width)


def print_using(fmt: str, *values) -> str:
    """The line ``PRINT USING fmt;values`` prints (numeric fields only, as in the listings)."""
    parts = _fields(fmt)
    nfields = sum(1 for kind, _ in parts if kind == "field")
    if nfields != len(values):
        raise ValueError(f"format has {nfields} fields, got {len(values)} values")
    out, k = [], 0
    for kind, text in parts:
        if kind == "text":
            out.append(text)
        else:
            out.append(_format_field(text, values[k]))
            k += 1
    return "".join(out)


@dataclass(frozen=True)
class Table:
    """Rows a program PRINTs: ``labels`` are the PRINT USING labels (t, x, v, ...),
    ``captions`` and ``units`` the program's own header lines, ``fmt`` the PRINT USING format,
    ``line`` the listing line that prints the rows."""

    title: str
    line: str
    fmt: str
    labels: tuple
    captions: tuple
    units: tuple
    rows: tuple

    def __len__(self):
        return len(self.rows)

    def column(self, label: str) -> np.ndarray:
        return np.array([r[self.labels.index(label)] for r in self.rows], dtype=float)

    def lines(self) -> list[str]:
        """The rows as the program prints them (PRINT USING)."""
        return [print_using(self.fmt, *row).rstrip() for row in self.rows]

    def text(self) -> str:
        head = ["  ".join(self.captions), "  ".join(self.units)]
        return "\n".join(head + self.lines())

    def cells(self) -> list[list[str]]:
        """Each row's values formatted with their PRINT USING fields."""
        specs = [t for kind, t in _fields(self.fmt) if kind == "field"]
        return [[_format_field(sp, v).strip() for sp, v in zip(specs, row)] for row in self.rows]

    def markdown(self) -> str:
        header = [f"{lab} {cap} {unit}" for lab, cap, unit in zip(self.labels, self.captions,
                                                                  self.units)]
        lines = ["| " + " | ".join(header) + " |", "|" + "---:|" * len(header)]
        lines += ["| " + " | ".join(row) + " |" for row in self.cells()]
        return "\n".join(lines)

    def thinned(self, every: int) -> "Table":
        """Every ``every``-th row, from the first, and always the last."""
        if int(every) != every or every < 1:
            raise ValueError(f"every must be a positive integer, got {every!r}")
        every = int(every)
        keep = list(range(0, len(self.rows), every))
        if self.rows and keep[-1] != len(self.rows) - 1:
            keep.append(len(self.rows) - 1)
        return Table(self.title, self.line, self.fmt, self.labels, self.captions, self.units,
                     tuple(self.rows[k] for k in keep))


@dataclass(frozen=True)
class Printout:
    """What a program prints: the vessel table (pass 1), the flight table (pass 2), the apex
    line, and for WROCKET the coast table printed after CONT."""

    program: str
    pass1: Table
    pass2: Table
    apex: str
    coast: Table | None = None

    def text(self) -> str:
        parts = [self.pass1.text(), "", self.pass2.text(), self.apex]
        if self.coast is not None:
            parts += ["", self.coast.text()]
        return "\n".join(parts)


@dataclass(frozen=True, eq=False)
class Run:
    """One run of a program.

    ``flight``: the :class:`Flight`.  ``printout``: everything it prints (unthinned).
    ``variables``: the program's constants as set (lines 170-260, and DT).  ``stored``: how
    many states pass 1 stored (indices 0 .. stored-1).  ``tt``: TT after the MOD 2 adjustment.
    ``burnout_index``: the stored index at which pass 2 stopped (N at the exit).
    ``pass1_end``/``pass2_end``: the statement that ended each loop.  ``messages``: what the
    interpreter would print besides the tables (e.g. "Division by zero in 820").
    ``inexact_subscripts``: pass-2 steps at which N=T/(DT/2) was not an exact integer (so
    the subscript rounding mattered); ``low_subscripts``: how many of them fell *below* the
    integer (where truncation would have read the previous sample).  ``pass1_exit``: the
    state that ended pass 1 (never stored): WROCKET {T, X}, GROCKET {T, P, R}.
    ``choked_steps`` (GROCKET): states stored by the choked loop (lines 390-490).
    """

    program: str
    flight: Flight
    printout: Printout
    variables: dict
    stored: int
    tt: float
    burnout_index: int
    pass1_end: str
    pass2_end: str
    messages: tuple
    inexact_subscripts: int
    low_subscripts: int
    pass1_exit: dict
    choked_steps: int | None = None

    def table(self, every: int = 1) -> Printout:
        p = self.printout
        return Printout(p.program, p.pass1.thinned(every), p.pass2.thinned(every), p.apex,
                        None if p.coast is None else p.coast.thinned(every))


_W_PASS1 = dict(
    line="370",
    fmt="t=#.### x=#.### v=##.# P=###### F=##.# M=#.### A=###.# ONDO=### K=###.# W=###.# ",
    labels=("t", "x", "v", "P", "F", "M", "A", "ONDO", "K", "W"),
    captions=("時刻", "水の位置", "噴出速度", "圧力", "力", "質量", "加速度", "温度",
              "水の運動エネ/秒", "大気を押しのける仕事率"),
    units=("[s]", "[m]", "[m/s]", "[N/mm]", "[N]", "[Kg]", "[m/ss]", "[K]", "[J/s]", "[J/s]"))
_W_PASS2 = dict(line="530", fmt="t=#.### VR=###.## XR=###.## ", labels=("t", "VR", "XR"),
                captions=("時間", "ロケットの速度", "ロケットの位置"), units=("[s]", "[m/s]", "[m]"))
_W_APEX = "最高点の時間###.##秒 水の割合###% 最高点の高さ###.#m"
_W_COAST = dict(line="670", fmt="t=#.### VR=##.## XR=##.##", labels=("t", "VR", "XR"),
                captions=("時間", "ロケットの速度", "ロケットの位置"), units=("[s]", "[m/s]", "[m]"))
_G_PASS1 = dict(
    line="400, 630",
    fmt="t=#.#### R=#.## R'=#.## P=###### V=### ONDO=### ONSOKU=### HONDO=### KYON=###",
    labels=("t", "R", "R'", "P", "V", "ONDO", "ONSOKU", "HONDO", "KYON"),
    captions=("時間", "気体密度", "噴流密度", "圧力", "噴出速度", "容器中の温度", "容器中の音速",
              "噴出気体の温度", "局所音速"),
    units=("[s]", "[Kg/mmm]", "[Kg/mmm]", "[N/mm]", "[m/s]", "[K]", "[m/s]", "[K]", "[m/s]"))
_G_PASS2 = dict(line="830", fmt="t=#.#### VR=###.# XR=###.###", labels=("t", "VR", "XR"),
                captions=("時間", "ロケットの速度", "ロケットの位置"), units=("[s]", "[m/s]", "[m]"))
_G_APEX = "最高点の時間##.##秒 最高点の高さ###.#m"


def _table(title, spec, rows):
    return Table(title=title, rows=tuple(tuple(float(v) for v in r) for r in rows), **spec)


def _overrides(defaults: dict, overrides: dict) -> dict:
    unknown = sorted(set(overrides) - set(defaults))
    if unknown:
        raise TypeError(f"unknown override(s) {unknown}; the program's variables are "
                        f"{sorted(defaults)}")
    p = {**defaults, **overrides}
    for k, v in p.items():
        if k in ("precision", "dim"):
            continue
        if not np.isfinite(float(v)):
            raise ValueError(f"{k} must be finite, got {v!r}")
    if not float(p["dt"]) > 0:
        raise ValueError(f"dt must be > 0, got {p['dt']!r}")
    if p["dim"] is not None and (int(p["dim"]) != p["dim"] or p["dim"] < 2):
        raise ValueError(f"dim must be an integer >= 2 or None, got {p['dim']!r}")
    return p


def _midpoints(y_even, dy_even, h):
    """Cubic Hermite values midway between samples y_even (spacing h) with derivatives dy."""
    y, d = np.asarray(y_even, float), np.asarray(dy_even, float)
    return (y[:-1] + y[1:]) / 2 + h * (d[:-1] - d[1:]) / 8


def _interleave(y_even, dy_even, h):
    """Samples at every step of pass 1 from pass 2's double steps: the even ones are pass 2's
    own values, the odd ones cubic Hermite interpolants (4th-order, like pass 2 itself)."""
    y_even = np.asarray(y_even, float)
    out = np.empty(2 * len(y_even) - 1)
    out[0::2] = y_even
    out[1::2] = _midpoints(y_even, dy_even, h)
    return out


_NOTES = ("velocity and height come from pass 2, which steps 2Δt: at even steps they are the "
          "program's values, at odd steps cubic Hermite interpolants between them (from V, and "
          "from the acceleration the program computes from the stored states)",
          "the series end at the burnout, the last even stored step where pass 2 stops; the "
          "printout (Run.printout) also has pass 1's last row(s) past it")


def wrocket_run(**overrides) -> Run:
    """Run the port of 資料1 WROCKET.BAS (the water rocket); returns the whole :class:`Run`.

    Overrides (lowercase program variables; defaults = the listing, ``WROCKET_DEFAULTS``):
    ``s`` effective nozzle area S [m²] (line 170, .00031/2), ``s1`` bottle cross-section S1
    [m²] (180, .0064), ``p0`` initial pressure P0 [Pa] (190, 200000), ``pa`` outside pressure
    PA [Pa] (200, 100000), ``m0`` dry mass M0 [kg] (210, .06), ``l`` bottle length L [m] (220,
    .25), ``x0`` initial air column X0 [m] (230, .2: water = (L-X0)/L = 20 %), ``h`` ratio of
    specific heats H (240, 1.4), ``row`` water density ROW [kg/m³] (250, 1000), ``t0`` T0 [K]
    (260, 300; unused by the program), ``dt`` the step DT [s] (310, .0002), ``dim`` the size of
    DIM X() (300, 5000; None = as large as needed), ``precision`` "single" (N88-BASIC's, the
    default) or "double".

    Flight series (aligned with ``t``, the pass-1 times from 0 to the burnout): what line 370
    prints — ``water_position`` X, ``exhaust_velocity`` V=S1/S*FNA(X), ``pressure``
    P0*(X0/X)^H, ``thrust`` F=ROW*S*V², ``mass`` M, ``acceleration`` A=F/M-9.8,
    ``temperature`` ONDO=300*(X0/X)^.4, ``kinetic_power`` K=(P-PA)*S*V, ``work_power``
    W=PA*S*V — and pass 2's ``velocity`` VR and ``height`` XR (see ``Flight.notes``).
    ``burnout`` = (T, XR, VR) where pass 2 stops; ``apex`` = line 620's T+VR/9.8, XR+VR²/19.6.
    Raises :class:`BasicError` where the interpreter would stop (see the module docstring).
    """
    p = _overrides(WROCKET_DEFAULTS, overrides)
    out = _wrocket_program(**p)
    v = out["variables"]
    dt = float(v["DT"])
    rows = np.array(out["printed"], dtype=float)
    tb, xb, vb = (float(z) for z in out["burnout"])
    m = _Basic.cint(out["burnout"][0] / v["DT"], 520, limit=False)    # N at the exit
    # velocity/height at every pass-1 step up to the burnout
    fr = np.array(out["flight_rows"], dtype=float).reshape(-1, 3)
    v_even = np.append(fr[:, 1], vb)
    x_even = np.append(fr[:, 2], xb)
    fnb = out["FNB"]
    a_even = np.array([float(fnb(out["X_"].get(k, 540))) for k in range(0, m + 1, 2)])
    velocity = _interleave(v_even, a_even, 2 * dt)
    height = _interleave(x_even, v_even, 2 * dt)
    n = m + 1
    t, X, V, P, F, M, A, ONDO, K, W = (rows[:n, j] for j in range(10))
    apex_t, fraction, apex_h = (float(z) for z in out["apex"])
    flight = Flight(
        t=t, pressure=P, temperature=ONDO, exhaust_velocity=V, thrust=F, mass=M,
        acceleration=A, velocity=velocity, height=height,
        burnout=Event(t=tb, height=xb, velocity=vb),
        apex=Event(t=apex_t, height=apex_h, velocity=0.0), g=9.8,
        liftoff=Event(t=0.0, height=0.0, velocity=0.0), rocket={k: float(z) for k, z in v.items()},
        method="faithful port of WROCKET.BAS", water_position=X, kinetic_power=K, work_power=W,
        notes=_NOTES + (f"pass 1 stored {out['stored']} states; pass 2 ended at "
                        f"'{out['pass2_end']}'",))
    printout = Printout(
        program="WROCKET.BAS",
        pass1=_table("pass 1: the water phase, every Δt (line 370)", _W_PASS1, out["printed"]),
        pass2=_table("pass 2: the flight, every 2Δt (line 530)", _W_PASS2, out["flight_rows"]),
        apex=print_using(_W_APEX, apex_t, fraction, apex_h),
        coast=_table("the coast after CONT (line 670)", _W_COAST, out["coast_rows"]))
    return Run(program="WROCKET.BAS", flight=flight, printout=printout,
               variables={k: float(z) for k, z in v.items()}, stored=out["stored"],
               tt=float(out["TT"]), burnout_index=m, pass1_end="340 WHILE ( X<=L )",
               pass2_end=out["pass2_end"], messages=out["messages"],
               inexact_subscripts=out["inexact_subscripts"],
               low_subscripts=out["low_subscripts"],
               pass1_exit={k: float(z) for k, z in out["pass1_exit"].items()})


def grocket_run(**overrides) -> Run:
    """Run the port of 資料2 GROCKET.BAS (the gas rocket); returns the whole :class:`Run`.

    Overrides (lowercase program variables; defaults = the listing, ``GROCKET_DEFAULTS``):
    ``s`` nozzle area S [m²] (line 170, .00031/2), ``v0`` vessel volume V0 [m³] (180,
    .0064*.25), ``h`` H (190, 1.4), ``m0`` dry mass M0 [kg] (200, .06), ``pa`` PA [Pa] (210,
    100000), ``p0`` P0 [Pa] (220, 300000), ``t0`` T0 [K] (230, 300), ``ma`` molar mass MA
    [kg/mol] (240, .029), ``cv`` molar C_V (250, 8.31*5/2), ``dt`` DT [s] (360, .0002), ``dim``
    the size of DIM R(), P(), V(), RR() (340, 1000; None = as large as needed),
    ``precision`` "single" (default) or "double".  R0 = MA*P0/(8.31*T0) (line 260).

    Flight series (aligned with ``t``, pass-1 times from 0 to the burnout): what lines 400/630
    print — ``density`` R, ``exit_density`` R'=FNR, ``pressure`` P, ``exhaust_velocity``
    V=FNV, ``temperature`` ONDO=MA*P/(R*8.31), ``exit_temperature`` HONDO=FNT — and, from the
    same functions, ``thrust`` RR*S*V² (the numerator of FNC, line 580), ``mass`` M0+R*V0,
    ``acceleration`` FNC, and the three energy rates [J/s] inside the bracket of FNB (each
    times S): ``internal_energy_power`` U = R'·S·V·CV·FNT/MA, ``kinetic_power``
    K = .5·R'·S·V³, ``work_power`` W = PA·S·V; ``choked`` (True for the states stored by
    the first loop, line 390); and ``exit_pressure``, which the program never computes:
    P·(2/(H+1))^(H/(H-1)) (= .528 P) in the choked loop, PA in the subsonic one (the premises
    of the two sets of functions; the energy equation uses PA in both).
    ``velocity``/``height`` from pass 2 (see ``Flight.notes``); ``burnout`` where pass 2 stops;
    ``apex`` = line 920's T+VR/9.8, XR+VR²/19.6.
    """
    p = _overrides(GROCKET_DEFAULTS, overrides)
    out = _grocket_program(**p)
    v = out["variables"]
    dt = float(v["DT"])
    rows = np.array(out["printed"], dtype=float)
    choked = np.array(out["choked"], dtype=bool)
    tb, xb, vb = (float(z) for z in out["burnout"])
    m = _Basic.cint(out["burnout"][0] / v["DT"], 810, limit=False)
    fr = np.array(out["flight_rows"], dtype=float).reshape(-1, 3)
    v_even = np.append(fr[:, 1], vb)
    x_even = np.append(fr[:, 2], xb)
    R_, RR_, V_, P_ = out["arrays"]
    fnc = out["FNC"]
    a_even = np.array([float(fnc(R_.get(k, 840), RR_.get(k, 840), V_.get(k, 840)))
                       for k in range(0, m + 1, 2)])
    velocity = _interleave(v_even, a_even, 2 * dt)
    height = _interleave(x_even, v_even, 2 * dt)
    n = m + 1
    t, R, RR, P, V, ONDO, _c, HONDO, _k = (rows[:n, j] for j in range(9))
    ch = choked[:n]
    S, V0, M0, PA, H = (float(v[k]) for k in ("S", "V0", "M0", "PA", "H"))
    CV, MA = float(v["CV"]), float(v["MA"])
    # the same quantities from the stored arrays the program uses in pass 2 (FNC's arguments)
    Rs = np.array([float(R_.get(k, 840)) for k in range(n)])
    RRs = np.array([float(RR_.get(k, 840)) for k in range(n)])
    Vs = np.array([float(V_.get(k, 840)) for k in range(n)])
    thrust = RRs * S * Vs ** 2
    mass = M0 + Rs * V0
    accel = np.array([float(fnc(R_.get(k, 840), RR_.get(k, 840), V_.get(k, 840)))
                      for k in range(n)])
    exit_pressure = np.where(ch, P * (2 / (H + 1)) ** (H / (H - 1)), PA)
    apex_t, apex_h = (float(z) for z in out["apex"])
    notes = _NOTES + (f"pass 1 stored {out['stored']} states ({out['choked_steps']} choked); "
                      f"pass 2 ended at '{out['pass2_end']}'",
                      "exit_pressure is not computed by the program: it is P·(2/(H+1))^(H/(H-1)) "
                      "in the choked loop and PA in the subsonic loop, the premises of the two "
                      "sets of functions; the energy equation uses PA in both")
    if out["messages"]:
        notes += ("the interpreter would print: " + "; ".join(out["messages"]),)
    flight = Flight(
        t=t, pressure=P, temperature=ONDO, exhaust_velocity=V, thrust=thrust, mass=mass,
        acceleration=accel, velocity=velocity, height=height,
        burnout=Event(t=tb, height=xb, velocity=vb),
        apex=Event(t=apex_t, height=apex_h, velocity=0.0), g=9.8,
        liftoff=Event(t=0.0, height=0.0, velocity=0.0), rocket={k: float(z) for k, z in v.items()},
        method="faithful port of GROCKET.BAS", density=R, exit_density=RR,
        exit_temperature=HONDO, exit_pressure=exit_pressure, choked=ch,
        kinetic_power=.5 * RR * S * V ** 3, work_power=PA * S * V,
        internal_energy_power=RR * S * V * CV * HONDO / MA, notes=notes)
    printout = Printout(
        program="GROCKET.BAS",
        pass1=_table("pass 1: the gas phase, every Δt (lines 400 choked, 630 subsonic)",
                     _G_PASS1, out["printed"]),
        pass2=_table("pass 2: the flight, every 2Δt (line 830)", _G_PASS2, out["flight_rows"]),
        apex=print_using(_G_APEX, apex_t, apex_h))
    return Run(program="GROCKET.BAS", flight=flight, printout=printout,
               variables={k: float(z) for k, z in v.items()}, stored=out["stored"],
               tt=float(out["TT"]), burnout_index=m, pass1_end=out["pass1_end"],
               pass2_end=out["pass2_end"], messages=out["messages"],
               inexact_subscripts=out["inexact_subscripts"],
               low_subscripts=out["low_subscripts"],
               pass1_exit={k: float(z) for k, z in out["pass1_exit"].items()},
               choked_steps=out["choked_steps"])


def wrocket(**overrides) -> Flight:
    """The port of 資料1 WROCKET.BAS: a :class:`Flight` (see :func:`wrocket_run`)."""
    return wrocket_run(**overrides).flight


def wrocket_apex(**overrides) -> float:
    """The apex height line 620 of WROCKET.BAS prints (XR+VR²/19.6), the same statements as
    :func:`wrocket_run` without building its tables and series: for a sweep of the listing
    (chapter 6's Fig. 8 from the program), two thirds of a run's cost.  Raises
    :class:`BasicError` where the interpreter would stop."""
    return float(_wrocket_program(**_overrides(WROCKET_DEFAULTS, overrides))["apex"][2])


def grocket(**overrides) -> Flight:
    """The port of 資料2 GROCKET.BAS: a :class:`Flight` (see :func:`grocket_run`)."""
    return grocket_run(**overrides).flight


def wrocket_table(every: int = 1, **overrides) -> Printout:
    """What WROCKET.BAS prints (pass 1 line 370, pass 2 line 530, the apex line 620, the coast
    line 670), each table keeping every ``every``-th row (and the last)."""
    return wrocket_run(**overrides).table(every)


def grocket_table(every: int = 1, **overrides) -> Printout:
    """What GROCKET.BAS prints (pass 1 lines 400/630, pass 2 line 830, the apex line 920), each
    table keeping every ``every``-th row (and the last)."""
    return grocket_run(**overrides).table(every)


# --- the listings, repaired -------------------------------------------------------------------

WROCKET_BAS = """\
110 ' SAVE "B:WROCKET.BAS",A
120 ' 水ロケットの運動 (大気圧中の噴射)
130 ' 1994.7.7 BY SASAGAWA
150 CLS 3:SCREEN 3,0,0,1:CONSOLE 0,25,0,1
160 '-----
170 S=.00031/2                 '有効噴出口断面積
180 S1=.0064                   '容器断面積
190 P0=200000!                 '容器内の初期の空気の圧力
200 PA=100000!                 '大気圧
210 M0=.06                     '容器の質量
220 L=.25                      '容器の長さ
230 X0=.2                      '容器中の初期の水の位置
240 H=1.4                      '空気の比熱比
250 ROW=1000                   '水の密度
260 T0=300                     '初めの気体の温度
270 DEF FNA(X)=S/S1*SQR( 2/ROW *( P0*(X0/X)^H-PA ) )
280 DEF FNB(X)=2*S*(P0*( X0/X )^H-PA)/(M0+ROW*S1*(L-X))-9.8   'ロケットの加速度
290 '-----
300 T=0 :X=X0:DIM X(5000!)
310 DT=.0002
320 PRINT "時刻 水の位置 噴出速度 圧力 力 質量 加速度 温度 水の運動エネ/秒 大気を押しのける仕事率"
330 PRINT "[s] [m] [m/s] [N/mm] [N] [Kg] [m/ss] [K] [J/s] [J/s]"
340 WHILE ( X<=L )
350 V=S1/S*FNA(X) :P=P0*( X0/X )^H :F=ROW*S*V^2 :M=M0+ROW*S1* (L-X) :A=F/M-9.8
360 X(I)=X
370 PRINT USING "t=#.### x=#.### v=##.# P=###### F=##.# M=#.### A=###.# ONDO=### K=###.# W=###.# ";T,X,V,P,F,M,A,300*(X0/X)^.4,(P-PA)*S*V,PA*S*V
390 K1=DT*FNA(X)
400 K2=DT*FNA(X+K1/2)
410 K3=DT*FNA(X+K2/2)
420 K4=DT*FNA(X+K3)
430 K=( K1+2*(K2+K3)+K4 )/6
440 T=T+DT: X=X+K ':VR=VR+A*DT :XR=XR+VR*DT:PRINT VR ,XR
450 I=I+1
460 WEND :TT=T-DT:IF TT/DT MOD 2<>0 THEN TT=TT-DT
470 '-----
480 T=0:XR=0:VR=0:DT=DT*2
490 PRINT "時間 ロケットの速度 ロケットの位置"
500 PRINT " [s] [m/s] [m]"
510 WHILE (T<=TT)
520 N=T/(DT/2) : IF X(N+2)=0 THEN 620
530 PRINT USING "t=#.### VR=###.## XR=###.## ";T,VR,XR
540 K1=DT*FNB( X(N) ) :L1=DT*VR
550 K2=DT*FNB(X(N+1)) :L2=DT*(VR+K1/2)
560 K3=DT*FNB(X(N+1)) :L3=DT*(VR+K2/2)
570 K4=DT*FNB(X(N+2)) :L4=DT*(VR+K3)
580 K=(K1+2*K2+2*K3+K4)/6 :LL=(L1+2*L2+2*L3+L4)/6
590 VR=VR+K:XR=XR+LL
600 T=T+DT
610 WEND
620 PRINT USING "最高点の時間###.##秒 水の割合###% 最高点の高さ###.#m";T+VR/9.8, (L-X0)/L*100, XR+VR^2/19.6
630 STOP
640 '-----
650 FOR T=TT TO 2.5 STEP .05
660 V=VR-9.8*(T-TT):X=XR+VR*(T-TT)-.5*9.8*(T-TT)^2
670 PRINT USING "t=#.### VR=##.## XR=##.##";T,V,X
680 IF V<0 THEN 700
690 NEXT T
700 END
"""
"""資料1 WROCKET.BAS as the port reads it: the transcription with the repairs of ``REPAIRS``
(the comments are placed back on their lines; nothing else is changed)."""

GROCKET_BAS = """\
110 'SAVE "B:GROCKET.BAS",A
120 '圧縮性気体 P'=P* 臨界圧力 --->P'=PA
130 '94.11.1 BY SASAGAWA
150 CLS 3:SCREEN 3,0,0,1:CONSOLE 0,25,0,1
160 '-----
170 S=.00031/2                 '噴出口の面積
180 V0=.0064*.25               '容器の体積
190 H=1.4                      '比熱比
200 M0=.06                     '容器の質量
210 PA=100000!                 '大気圧
220 P0=300000!                 '容器の初期の圧力
230 T0=300                     '容器中の気体初期の温度
240 MA=29*.001                 '空気1molの質量
250 CV=8.31*5/2                '空気の定積モル比熱
260 R0=MA*P0/(8.31*T0)         '容器中の気体の初期の密度
270 DEF FNR(P,R)=R*(2/(H+1))^(1/(H-1))
280 DEF FNV(P,R)=SQR( 2*H*P/(R*(1+H)) )
290 DEF FNA(P,R)=-(S/V0)*FNR(P,R)*FNV(P,R)
300 DEF FNT(P,R)=MA*P/(R*8.31)*2/(H+1)            ' T'
310 DEF FNB(P,R)=-S/(2.5*V0)*( FNR(P,R)*FNV(P,R)*CV*FNT(P,R)/MA+.5*FNR(P,R)*FNV(P,R)^3+PA*FNV(P,R))
320 'DEF FNC(P,R)=FNR(P,R)*S*FNV(P,R)^2/(M0+R*V0)
330 '-----
340 T=0 :DIM R(1000):DIM P(1000):DIM V(1000):DIM RR(1000)
350 P=P0:R=R0
360 DT=.0002
370 PRINT "時間 気体密度 噴流密度 圧力 噴出速度 容器中の温度 容器中の音速 噴出気体の温度 局所音速"
380 PRINT "[s] [Kg/mmm] [Kg/mmm] [N/mm] [m/s] [K] [m/s] [K] [m/s]"
390 WHILE ( .528*P>=100000! )
400 PRINT USING "t=#.#### R=#.## R'=#.## P=###### V=### ONDO=### ONSOKU=### HONDO=### KYON=###";T,R,FNR(P,R),P,FNV(P,R), MA*P/(R*8.31),SQR( H*P/R ), FNT(P,R), SQR ( H*8.31*FNT(P,R)/MA )
410 P(I)=P:R(I)=R:V(I)=FNV(P,R):RR(I)=FNR(P,R)
420 K1=DT*FNA(P,R)          :L1=DT*FNB(P,R)
430 K2=DT*FNA(P+L1/2,R+K1/2):L2=DT*FNB(P+L1/2,R+K1/2)
440 K3=DT*FNA(P+L2/2,R+K2/2):L3=DT*FNB(P+L2/2,R+K2/2)
450 K4=DT*FNA(P+L3,R+K3)    :L4=DT*FNB(P+L3,R+K3)
460 K=(K1+2*K2+2*K3+K4)/6   :L=(L1+2*L2+2*L3+L4)/6
470 R=R+K: P=P+L
480 T=T+DT : I=I+1
490 WEND
500 PRINT
510 STOP
520 '-----
530 DEF FNR(P,R)=R*(PA/P)^(1/H)
540 DEF FNV(P,R)=SQR( 2*H/(H-1)*(P/R)*(1-(PA/P)^((H-1)/H) ) )
550 DEF FNA(P,R)=-(S/V0)*FNR(P,R)*FNV(P,R)
560 DEF FNT(P,R)=MA*P/(R*8.31)*( 1-(H-1)/2*FNV(P,R)^2*R/(H*P) )
570 DEF FNB(P,R)=-S/(2.5*V0)*( FNR(P,R)*FNV(P,R)*CV*FNT(P,R)/MA+.5*FNR(P,R)*FNV(P,R)^3+PA*FNV(P,R))
580 DEF FNC(R,RR,V)=RR*S*V^2/(M0+R*V0)-9.8
590 '-----
600 WHILE ( P>PA+200)
610 'PRINT 1-(PA/P)^( (H-1)/H )
620 IF 1-(PA/P)^( (H-1)/H ) <=.0002 THEN 730
630 PRINT USING "t=#.#### R=#.## R'=#.## P=###### V=### ONDO=### ONSOKU=### HONDO=### KYON=###";T,R,FNR(P,R),P,FNV(P,R), MA*P/(R*8.31),SQR( H*P/R ), FNT(P,R), SQR ( H*8.31*FNT(P,R)/MA )
640 P(I)=P:R(I)=R:V(I)=FNV(P,R):RR(I)=FNR(P,R)
650 K1=DT*FNA(P,R)          :L1=DT*FNB(P,R)
660 K2=DT*FNA(P+L1/2,R+K1/2):L2=DT*FNB(P+L1/2,R+K1/2)
670 K3=DT*FNA(P+L2/2,R+K2/2):L3=DT*FNB(P+L2/2,R+K2/2)
680 K4=DT*FNA(P+L3,R+K3)    :L4=DT*FNB(P+L3,R+K3)
690 K=(K1+2*K2+2*K3+K4)/6 :L=(L1+2*L2+2*L3+L4)/6
700 R=R+K: P=P+L
710 T=T+DT : I=I+1
720 WEND
730 STOP
740 TT=T-DT: IF TT/DT MOD 2<>0 THEN TT=TT-DT
750 '-----
760 T=0:XR=0 :VR=0 :DT=2*DT
770 PRINT
780 PRINT "時間 ロケットの速度 ロケットの位置"
790 PRINT "[s] [m/s] [m]"
800 WHILE (T<=TT)
810 N=T/(DT/2)
820 IF 1-(PA/P(N+2))^((H-1)/H) <=0 THEN 920
830 PRINT USING "t=#.#### VR=###.# XR=###.###";T,VR,XR
840 K1=DT*FNC(R(N),RR(N),V(N)): L1=DT*VR
850 K2=DT*FNC( R(N+1),RR(N+1),V(N+1) ) :L2=DT*(VR+K1/2)
860 K3=DT*FNC( R(N+1), RR(N+1), V(N+1) ) :L3=DT*(VR+K2/2)
870 K4=DT*FNC( R(N+2), RR(N+2), V(N+2) ) :L4=DT*(VR+K3)
880 KK=(K1+2*K2+2*K3+K4)/6 : LL=(L1+2*L2+2*L3+L4)/6
890 VR=VR+KK:XR=XR+LL
900 T=T+DT
910 WEND
920 PRINT USING "最高点の時間##.##秒 最高点の高さ###.#m";T+VR/9.8,XR+VR^2/19.6
930 END
"""
"""資料2 GROCKET.BAS as the port reads it: the transcription with the repairs of ``REPAIRS``."""

REPAIRS = (
    # (program, line, as transcribed, as repaired, why)
    ("WROCKET", "180", "S1= 0064", "S1=.0064",
     "the decimal point is lost; S1 = π·0.045² = .00636 m² (§3), and 64 m² is absurd"),
    ("WROCKET", "210", "MO=.06", "M0=.06",
     "letter O for digit 0 (line 350 reads M0; the text's M₀ = 60 g)"),
    ("WROCKET", "270, 280", "PO, MO", "P0, M0",
     "letter O for digit 0: P0 is set in line 190, M0 in 210; as distinct BASIC variables PO and "
     "MO would be 0"),
    ("WROCKET", "270-660", "\\*", "*", "a Markdown escape of the transcription"),
    ("WROCKET", "all", "one run-on paragraph; comments displaced (e.g. '180 S1= 0064' after "
     "'容器断面積', '250 ROW=1000' / '水の密度' on separate rows)",
     "one statement line per line number, each comment after its statement",
     "layout only; the comment of each line is the one that describes its variable"),
    ("WROCKET", "320, 330", "header and unit strings wrapped, units out of order "
     "('[N] [Kg] [m [K] [J/s] [m/ss] [J/s]')",
     '"[s] [m] [m/s] [N/mm] [N] [Kg] [m/ss] [K] [J/s] [J/s]"',
     "one unit per column of line 370 (x [m], v [m/s], P [N/mm] = N/m², F [N], M [Kg], "
     "A [m/ss] = m/s², ONDO [K], K and W [J/s]); the captions only label the table"),
    ("WROCKET", "390-410", "390 K1=DT*FNA(X) K2=DT*FNA(X+K1/2) 400 410 K3=...",
     "390 K1=... / 400 K2=... / 410 K3=...",
     "the line number 400 is displaced after its statement"),
    ("WROCKET", "450", "l=l+1", "I=I+1",
     "lower-case l for I: line 360 stores X(I); with a separate variable l every state would be "
     "stored in X(0) and pass 2 would stop at once"),
    ("WROCKET", "620", "最 高点 ... T+VR/9 .8", "最高点 ... T+VR/9.8",
     "a space inserted by the line wrap"),
    ("WROCKET", "670", '":T.V.X', '";T,V,X',
     "the separators of the PRINT USING list read as periods (T.V.X is not a BASIC expression)"),
    ("GROCKET", "200", "MO=.06", "M0=.06", "letter O for digit 0 (line 580 reads M0)"),
    ("GROCKET", "260", "RO=MA*PO/(8.31*TO)", "R0=MA*P0/(8.31*T0)",
     "letter O for digit 0: line 350 reads R0; P0 and T0 are set in lines 220, 230"),
    ("GROCKET", "170-260", "comments on the line before or after their statement",
     "each comment after its statement", "layout only"),
    ("GROCKET", "310, 570", "DEF FNB(P,R)=- / S/(2.5*V0)*(... / *FNV( / P,R)...",
     "one line", "the line wrap of the transcription"),
    ("GROCKET", "570", "FNV(P,R)<sup>3</sup>", "FNV(P,R)^3",
     "HTML superscript for BASIC's ^ (line 310 has ^3 in the same place)"),
    ("GROCKET", "540, 560", "(H- / 1)", "(H-1)", "the line wrap"),
    ("GROCKET", "550", "-(S/VO)", "-(S/V0)", "letter O for digit 0 (V0 is set in line 180)"),
    ("GROCKET", "360-380", 'the strings of 370 (captions) and 380 (units) wrapped and mixed into '
     '360; "容気 / 中の音速"; "ſ / m/sl"',
     '370 PRINT "時間 気体密度 ... 局所音速" / 380 PRINT "[s] [Kg/mmm] ... [m/s]"',
     "one caption and one unit per column of line 400; 容器中の音速 (sound speed in the "
     "vessel) as 容器中の温度 before it; [m/s] for the garbled bracket"),
    ("GROCKET", "400, 630", 'format string wrapped: "... ONSO / KU=### ..."',
     '"t=#.#### R=#.## R\'=#.## P=###### V=### ONDO=### ONSOKU=### HONDO=### KYON=###"',
     "ONSOKU (音速, the vessel's sound speed SQR(H*P/R)) split by the wrap; the spacing "
     "between fields is not recoverable and has no effect on the numbers"),
    ("GROCKET", "410-480", "line numbers 420-480 displaced one statement down "
     "('410 P(I)=... K1=...  420  K2=...')",
     "410 P(I)=... / 420 K1=... / 430 K2=... / ... / 480 T=T+DT : I=I+1",
     "as lines 640-710 of the second loop, which the transcription numbers correctly"),
    ("GROCKET", "680", "FNA(P+L3.R+K3), FNB(P+L3.R+K3)", "FNA(P+L3,R+K3), FNB(P+L3,R+K3)",
     "comma read as a period (line 450 has the comma)"),
    ("GROCKET", "750", "·-----", "'-----", "the apostrophe of a comment read as a dot"),
    ("GROCKET", "830", '":T.VR.XR', '";T,VR,XR', "separators read as periods"),
    ("GROCKET", "840", "DT^*FNC(...): L1=DT^*VR", "DT*FNC(...): L1=DT*VR",
     "a stray ^ before the escaped *"),
    ("GROCKET", "920", "XR+VR^2/19 / .6", "XR+VR^2/19.6", "the line wrap (WROCKET line 620 has "
     "19.6 = 2·9.8)"),
)
"""Every repair of the transcription (seed text of the paper): (program, line, transcribed,
repaired, why).  Nothing that is a genuine feature of a program is "repaired": e.g. the literal
100000! in GROCKET line 390, the 2.5 (= C_V/R) in FNB, the 300 and .4 in WROCKET line 370 stay."""


def side_by_side(program: str) -> list[tuple[str, str]]:
    """The listing beside its port: ``[(basic_lines, python_code), ...]`` in program order.

    The Python side is ``inspect.getsource`` of the function that runs (so what is shown is
    the running code), cut at its comments that name listing lines (``# 370 ...``); the BASIC
    side is the repaired listing's lines named there.  Listing lines that no statement ports
    (remarks, ``'-----``) get an empty Python side; set-up code of the port that no listing
    line names gets an empty BASIC side.
    """
    import inspect
    import re

    name = program.upper().removesuffix(".BAS")
    if name not in ("WROCKET", "GROCKET"):
        raise ValueError("program must be 'WROCKET' or 'GROCKET'")
    listing = WROCKET_BAS if name == "WROCKET" else GROCKET_BAS
    func = _wrocket_program if name == "WROCKET" else _grocket_program
    lines = {int(ln.split()[0]): ln for ln in listing.splitlines()}
    src = inspect.getsource(func).splitlines()
    body = src[1:]                                  # the def line goes with the set-up block
    blocks: list[tuple[list[int], list[str]]] = [([], [src[0]])]
    head = re.compile(r"^\s*#\s+(\d{3})\b")
    for ln in body:
        if head.match(ln):
            text = ln.split("#", 1)[1]
            nums = []                               # "370", "320, 330", "770-790", "a / b"
            for lo, hi in re.findall(r"(?:^|/|,)\s*(\d{3})(?:-(\d{3}))?\b", text):
                nums += [n for n in lines if int(lo) <= n <= int(hi or lo)]
            prev_nums, prev_code = blocks[-1]
            between = [n for n in lines if prev_nums and nums and max(prev_nums) < n < min(nums)]
            if prev_code or not prev_nums or between:
                blocks.append((nums, []))
            else:                                   # consecutive listing lines: one block
                prev_nums.extend(nums)
            continue
        if ln.strip().startswith("#") and blocks[-1][0] and not blocks[-1][1]:
            continue                                # a continuation of the listing comment
        blocks[-1][1].append(ln)
    out: list[tuple[str, str]] = []
    shown: set[int] = set()
    for nums, code in blocks:
        for k in sorted(n for n in lines if n not in shown and nums and n < min(nums)):
            out.append((lines[k], ""))              # listing lines with no port before this
            shown.add(k)
        text = "\n".join(c for c in code if c.strip()).rstrip()
        out.append(("\n".join(lines[n] for n in nums if n not in shown), text))
        shown.update(nums)
    for k in sorted(set(lines) - shown):
        out.append((lines[k], ""))
    return out


# --- the cross-check in PC-BASIC ---------------------------------------------------------------

_N88_SCREEN_SETUP = "CLS 3:SCREEN 3,0,0,1:CONSOLE 0,25,0,1"
_PCBASIC_OUT = "OUT.TXT"
_PCBASIC_MESSAGE = re.compile(r"^([A-Za-z][A-Za-z' ]*) in (\d+)\W*$")


def _split_comment(code: str) -> tuple[str, str]:
    """(statement, comment): the comment starts at the first ' outside a string literal."""
    in_string = False
    for k, c in enumerate(code):
        if c == '"':
            in_string = not in_string
        elif c == "'" and not in_string:
            return code[:k], code[k:]
    return code, ""


def pcbasic_listing(program: str) -> str:
    """A repaired listing (``WROCKET_BAS``, ``GROCKET_BAS``) as PC-BASIC runs it.

    PC-BASIC (PyPI ``pcbasic``) emulates GW-BASIC, another Microsoft BASIC, with single
    precision in Microsoft binary format (4 bytes, a 24-bit mantissa as N88-BASIC's).  The
    changes are mechanical and leave every numerical statement as it is:

    - comments (from a ``'`` outside a string literal to the end of the line) are removed; a
      line that is only a comment becomes ``REM``, so that every line number stays;
    - non-ASCII characters inside string literals (the Japanese captions, and the words around
      the numeric fields of the apex lines 620/920) are removed: GW-BASIC has no Japanese
      character set.  The ``#``, ``.`` and ``%`` of every PRINT USING format are ASCII and
      stay, so the numeric fields are the listing's (line 620 becomes
      ``"###.## ###% ###.#m"``);
    - the N88-only screen set-up of line 150 (``CLS 3:SCREEN 3,0,0,1:CONSOLE 0,25,0,1``)
      becomes ``REM``: it has no numerical effect, and PC-BASIC stops at it (CONSOLE is a
      Syntax error, ``SCREEN 3,0,0,1`` an Illegal function call);
    - every ``PRINT`` becomes ``PRINT #1,`` and a line ``OPEN "O",#1,"OUT.TXT"`` is inserted
      before the first line, because printing to the emulated screen is slow (WROCKET took
      30 s against 15 s to a file) and the screen wraps at 80 columns: a WROCKET pass-1 row,
      80 characters with the format's trailing space, would be followed by a blank line.

    STOP stays (:func:`run_in_pcbasic` continues it with CONT, as the paper's reader would).
    Anything else that is not ASCII raises ``ValueError``.
    """
    lines = []
    for text in program.splitlines():
        number, _, body = text.partition(" ")
        if not number.isdigit():
            raise ValueError(f"not a numbered BASIC line: {text!r}")
        code = _split_comment(body)[0].strip()
        if code == _N88_SCREEN_SETUP:
            code = ""
        # a split at '"' puts string literals at the odd indices (the last may be unclosed)
        parts = code.split('"')
        for k in range(len(parts)):
            if k % 2:
                parts[k] = "".join(c for c in parts[k] if c.isascii())
            else:
                if not parts[k].isascii():
                    raise ValueError(f"non-ASCII code outside a string in line {number}")
                parts[k] = re.sub(r"\bPRINT\b", "PRINT #1,", parts[k])
        lines.append(f"{number} " + ('"'.join(parts) or "REM"))
    if not lines:
        raise ValueError("empty listing")
    first = int(lines[0].split()[0])
    if first == 0:
        raise ValueError("no line number is free before the first line")
    lines.insert(0, f'{first - 1} OPEN "O",#1,"{_PCBASIC_OUT}"')
    return "\n".join(lines) + "\n"


def pcbasic_cache_dir() -> "Path":
    """Where :func:`run_in_pcbasic` keeps the printouts it has made (``cache=True``): a
    directory of this user's in the system's temporary directory.  Chapter 15 and
    tests/test_pcbasic.py run the same listing; the second is served the first's printout."""
    import os
    import tempfile
    from pathlib import Path

    return Path(tempfile.gettempdir()) / f"rocketbook-pcbasic-{os.getuid()}"


def _pcbasic_key(listing: str) -> str:
    """What decides a printout: the listing PC-BASIC runs, PC-BASIC's version, and the code
    of this module that runs it."""
    import hashlib
    import inspect
    from importlib.metadata import version

    h = hashlib.sha256()
    for part in (listing, version("pcbasic"), inspect.getsource(run_in_pcbasic),
                 inspect.getsource(_run_in_pcbasic)):
        h.update(part.encode() + b"\0")
    return h.hexdigest()[:24]


def run_in_pcbasic(program: str, workdir, cache: bool = False) -> str:
    """What the repaired listing ``program`` prints in PC-BASIC (:func:`_run_in_pcbasic`,
    in ``workdir``).  With ``cache``, a printout made before by the same listing, the same
    PC-BASIC and this same code (:func:`_pcbasic_key`) is read from
    :func:`pcbasic_cache_dir` instead of running the emulator again (about 13 s), and a new
    one is kept there; a caller that finds another one running the same listing waits for
    its printout."""
    if not cache:
        return _run_in_pcbasic(program, workdir)
    import fcntl
    import os

    where = pcbasic_cache_dir()
    where.mkdir(mode=0o700, exist_ok=True)
    key = _pcbasic_key(pcbasic_listing(program))
    kept = where / f"{key}.txt"
    with open(where / f"{key}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if kept.is_file():
            return kept.read_text(encoding="ascii")
        text = _run_in_pcbasic(program, workdir)
        part = where / f"{key}.{os.getpid()}.part"
        part.write_text(text, encoding="ascii")
        os.replace(part, kept)
    return text


def _run_in_pcbasic(program: str, workdir) -> str:
    """Run a repaired listing in PC-BASIC, headless; returns what the program printed.

    ``program`` is a repaired listing (``WROCKET_BAS``, ``GROCKET_BAS``), run as
    :func:`pcbasic_listing` makes it, with the PC-BASIC Python API (package ``pcbasic``,
    imported here so that this module does not need it).  ``workdir`` is an existing
    directory; PC-BASIC's drive Z: is mapped to it and the printout is written there to
    ``OUT.TXT``.  The return value is that file's text, with ``\\n`` line ends and without
    the end-of-file byte \\x1a.

    Where the program STOPs (the interpreter prints "Break in 630") the run continues with
    CONT.  A message that does not stop the program ("Division by zero", in the GW-BASIC
    family) is not returned; an error that stops it ("Illegal function call in 270", ...)
    raises :class:`BasicError`.  The emulator is slow: at their defaults WROCKET took 14-16 s
    and GROCKET 9 s where this was written.
    """
    import io
    from pathlib import Path

    import pcbasic

    workdir = Path(workdir)
    out = workdir / _PCBASIC_OUT
    out.unlink(missing_ok=True)                 # a stale printout must not pass for this one
    listing = pcbasic_listing(program)
    with pcbasic.Session(output_streams=[io.BytesIO()], input_streams=[],
                         devices={"Z": str(workdir)}, current_device="Z:") as session:
        refused = session.execute(listing)      # entering lines prints only on an error
        if refused.strip():
            raise RuntimeError(f"PC-BASIC did not accept the listing: {refused.strip()}")
        screen = session.execute("RUN")
        for _ in range(100):                    # the listings have 1 or 2 STOPs
            stops = [m.groups() for m in map(_PCBASIC_MESSAGE.match, screen.splitlines())
                     if m]
            errors = [(msg, line) for msg, line in stops if msg != "Break"]
            if errors:
                raise BasicError(errors[0][0], int(errors[0][1]), "in PC-BASIC")
            if not stops:
                break
            screen = session.execute("CONT")
        else:
            raise RuntimeError("PC-BASIC: the program does not end")
    if not out.is_file():
        raise RuntimeError(f"PC-BASIC wrote no {_PCBASIC_OUT} in {workdir}")
    text = out.read_bytes().rstrip(b"\x1a").decode("ascii")
    return text.replace("\r\n", "\n")
