"""Line finding and tracking: ground points of marking pixels -> a tracked three-marking road.

The road is one centre curve (the dashed middle marking) as a polyline in base_footprint with the
left border wL to its left and the right border wR to its right (normal offsets, so tight curves
are exact). Each frame the previous curve is moved by the odometry increment, every point is
assigned to the nearest of the three offset lines within a gate, and one linear least-squares
problem corrects the curve (a smooth cubic B-spline of normal offsets along the arc) and both lane
widths at once, so a marking hidden by an obstacle or a gap of the dashed line is carried by the
others. Without a track, a histogram search over headings finds parallel markings and the dashed
one (gaps along it) tells which is which.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

LEFT, MIDDLE, RIGHT = 0, 1, 2
NAMES = ("left", "middle", "right")
SIDE = np.array([1.0, 0.0, -1.0])  # offset of each marking from the centre in units of its lane width


@dataclass
class TrackerParams:
    lane_width: float = 0.9          # nominal lane width [m] (marking centre to marking centre)
    min_lane_width: float = 0.6
    max_lane_width: float = 1.2
    max_start_angle: float = math.radians(60.0)  # heading search range at initialisation
    init_range: float = 1.4          # m of road ahead of the crop start used to initialise
    init_step: float = 0.35          # m by which the initial fit extends its reach per pass
    gates: tuple[float, ...] = (0.15, 0.07)  # assignment gates of the fit passes per frame [m]
    converged: float = 0.01          # m; a pass correcting less than this ends the frame's fit
    max_curvature: float = 0.8       # 1/m, centre curve (inner border r = 1/k - lane width); beyond: restart
    knot_spacing: float = 0.4        # m between B-spline knots of the curve correction
    smoothness: float = 4.0  # weight of the correction's second differences
    damping: float = 0.05            # weight pulling the correction to zero where no data is
    width_prior: float = 200.0       # weight pulling lane widths to the nominal width
    huber: float = 0.02              # m, residual scale of the robust weights
    min_line_points: int = 12        # inliers for a marking to count as seen
    min_points: int = 40             # inliers for the road to count as found
    lost_after: int = 5              # frames without a found road before the track is dropped
    behind: float = 0.3              # m of curve kept behind the robot
    ahead: float = 3.6               # m of curve kept ahead of the robot
    spacing: float = 0.025           # m between curve vertices
    dash_coverage: float = 0.72      # along-line coverage below which a marking counts as dashed
    identity_frames: int = 15        # frames of a solid middle next to a dashed border -> re-initialise

    def check(self) -> None:
        if not 0 < self.min_lane_width <= self.lane_width <= self.max_lane_width:
            raise ValueError("road: need 0 < min_lane_width <= lane_width <= max_lane_width, got "
                             f"{self.min_lane_width}, {self.lane_width}, {self.max_lane_width}")
        if not self.gates or min(self.gates) <= 0 or max(self.gates) >= self.min_lane_width / 2:
            raise ValueError(f"road: gates must be > 0 and below min_lane_width/2, got {self.gates}")
        if self.knot_spacing <= 0.05:
            raise ValueError(f"road: knot_spacing must be > 0.05 m, got {self.knot_spacing}")


@dataclass
class MarkingFit:
    """One marking after the fit: its inlier points and the arc range they support."""

    points: np.ndarray               # inliers (N×2) in base_footprint
    s: np.ndarray                    # their arc positions along the centre curve
    coverage: float = 0.0            # occupied fraction of 5 cm bins over the supported arc

    @property
    def seen(self) -> bool:
        return self.points.shape[0] > 0


@dataclass
class RoadEstimate:
    found: bool
    centre: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # polyline (M×2)
    arc: np.ndarray = field(default_factory=lambda: np.zeros(0))          # arc of each vertex, 0 at the robot
    width_left: float = 0.0
    width_right: float = 0.0
    markings: list[MarkingFit] = field(default_factory=list)
    initialised: bool = False          # this frame started a new track


def tangents(poly: np.ndarray) -> np.ndarray:
    d = np.empty_like(poly)
    d[1:-1] = poly[2:] - poly[:-2]
    d[0] = poly[1] - poly[0]
    d[-1] = poly[-1] - poly[-2]
    return d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)[:, None]


def nearest_vertex(poly: np.ndarray, t: np.ndarray, points: np.ndarray, spacing: float,
                   stride: int = 4) -> np.ndarray:
    """Index of the nearest vertex of an evenly spaced smooth polyline for each point: the nearest
    of every `stride`-th vertex, then a step along its tangent to the foot point."""
    coarse = poly[::stride]
    d2 = (coarse ** 2).sum(axis=1)[None, :] - 2.0 * points @ coarse.T
    i = np.argmin(d2, axis=1) * stride
    rel = points - poly[i]
    along = rel[:, 0] * t[i, 0] + rel[:, 1] * t[i, 1]
    return np.clip(i + np.rint(along / spacing).astype(int), 0, poly.shape[0] - 1)


def arc_length(poly: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(poly, axis=0).T))])


def bspline_design(s: np.ndarray, s_lo: float, h: float, n_basis: int) -> np.ndarray:
    """Uniform cubic B-spline basis values (N×n_basis) at s; knots at s_lo + j h."""
    u = np.clip((s - s_lo) / h, 0.0, n_basis - 3 - 1e-9)
    j = np.floor(u).astype(int)
    t = u - j
    t2, t3 = t * t, t * t * t
    vals = np.column_stack([(1 - t) ** 3, 3 * t3 - 6 * t2 + 4, -3 * t3 + 3 * t2 + 3 * t + 1, t3]) / 6.0
    A = np.zeros((s.size, n_basis))
    rows = np.arange(s.size)[:, None]
    A[rows, j[:, None] + np.arange(4)] = vals
    return A


def coverage(s: np.ndarray, s0: float, s1: float, bin_size: float = 0.05) -> float:
    if s1 - s0 < bin_size or s.size == 0:
        return 0.0
    n = int(math.ceil((s1 - s0) / bin_size))
    occupied = np.count_nonzero(np.bincount(np.clip(((s - s0) / bin_size).astype(int), 0, n - 1), minlength=n))
    return occupied / n


class RoadTracker:
    def __init__(self, params: TrackerParams | None = None, view: tuple[float, float] = (0.3, 2.6)) -> None:
        self.p = params or TrackerParams()
        self.p.check()
        self.view = view                 # x range of the ground that is seen (crop)
        self.centre: np.ndarray | None = None
        self.widths = np.array([self.p.lane_width, self.p.lane_width])
        self.misses = 0
        self.identity_doubt = 0
        self.passes = 0                  # fit passes run (for profiling)
        p = self.p
        self._arc = np.arange(-p.behind, p.ahead + 1e-9, p.spacing)
        self._n_basis = int(math.ceil((self._arc[-1] - self._arc[0]) / p.knot_spacing)) + 3
        D2 = np.diff(np.eye(self._n_basis), 2, axis=0)
        self._reg = p.smoothness * D2.T @ D2 + p.damping * np.eye(self._n_basis)
        self._vertex_basis = bspline_design(self._arc, self._arc[0], p.knot_spacing, self._n_basis)

    # -- public -----------------------------------------------------------------------------
    def reset(self) -> None:
        self.centre = None
        self.widths[:] = self.p.lane_width
        self.misses = 0
        self.identity_doubt = 0

    def predict(self, T_prev_curr: np.ndarray | None) -> None:
        """Moves the tracked curve into the current base frame; T_prev_curr: 3×3 planar pose of the
        current base frame in the previous one (odometry increment)."""
        if self.centre is None or T_prev_curr is None:
            return
        R, t = T_prev_curr[:2, :2], T_prev_curr[:2, 2]
        self.centre = (self.centre - t) @ R

    def update(self, points: np.ndarray) -> RoadEstimate:
        """One frame: ground points (N×2) of marking pixels -> the road estimate."""
        points = np.asarray(points, float).reshape(-1, 2)
        points = points[np.all(np.isfinite(points), axis=1)]
        initialised = False
        if self.centre is None:
            if not self._initialise(points):
                return RoadEstimate(False)
            initialised = True
        est = self._fit(points, self.p.gates)
        est.initialised = initialised
        if not est.found:
            self.misses += 1
            if initialised or self.misses > self.p.lost_after:
                self.reset()
            return RoadEstimate(False)
        self.misses = 0
        if self._identity_doubtful(est) or self._too_curved(est):
            # the track slipped (labels or shape no longer plausible): start over on this frame
            self.reset()
            return self.update(points) if not initialised else RoadEstimate(False)
        return est

    def _too_curved(self, est: RoadEstimate) -> bool:
        """The centre curve bends more than any course allows over the measured stretch."""
        seen = [m.s for m in est.markings if m.seen]
        if not seen:
            return False
        s0 = max(min(float(a.min()) for a in seen), est.arc[0])
        s1 = min(max(float(a.max()) for a in seen), est.arc[-1])
        m = (est.arc >= s0) & (est.arc <= s1)
        if m.sum() < 5:
            return False
        t = tangents(est.centre[m])
        heading = np.unwrap(np.arctan2(t[:, 1], t[:, 0]))
        # curvature over windows of 0.2 m: single-vertex noise is not a bend
        w = max(1, int(round(0.2 / self.p.spacing)))
        if heading.size <= w:
            return False
        kappa = np.abs(heading[w:] - heading[:-w]) / (w * self.p.spacing)
        return bool(kappa.max() > self.p.max_curvature)

    # -- initialisation ---------------------------------------------------------------------
    def _initialise(self, points: np.ndarray) -> bool:
        p = self.p
        near = points[points[:, 0] < self.view[0] + p.init_range]
        if near.shape[0] < p.min_points:
            return False
        angles = np.linspace(-p.max_start_angle, p.max_start_angle, int(round(2 * p.max_start_angle /
                                                                             math.radians(2.0))) + 1)
        bin_size, half = 0.02, 3.0
        nb = int(2 * half / bin_size)
        lat = -np.outer(np.sin(angles), near[:, 0]) + np.outer(np.cos(angles), near[:, 1])
        idx = np.clip(((lat + half) / bin_size).astype(int), 0, nb - 1) + (np.arange(angles.size) * nb)[:, None]
        hist = np.bincount(idx.ravel(), minlength=angles.size * nb).reshape(angles.size, nb).astype(float)
        hist = hist[:, :-1] + hist[:, 1:]  # 4 cm bins sliding by 2 cm: a marking never splits
        best = int(np.argmax((hist ** 2).sum(axis=1)))
        psi = float(angles[best])
        h = hist[best]
        peaks = self._peaks(h, bin_size, half)
        if len(peaks) < 2:
            return False
        c, s = math.cos(psi), math.sin(psi)
        along = near[:, 0] * c + near[:, 1] * s
        lat_b = lat[best]
        info = []
        for off in peaks:
            m = np.abs(lat_b - off) < 0.04
            a = np.sort(along[m])
            cov = coverage(a, a[0], a[-1]) if a.size else 0.0
            info.append((off, int(m.sum()), cov, a[-1] - a[0] if a.size else 0.0))
        hyp = self._best_hypothesis(info)
        if hyp is None:
            return False
        mid_off, wl, wr = hyp
        self.widths[:] = (wl, wr)
        s_ax = np.arange(-p.behind, p.ahead + 1e-9, p.spacing)
        self.centre = np.column_stack([s_ax * c - mid_off * s, s_ax * s + mid_off * c])
        # grow the fitted stretch in steps short enough that the straight extension of the curve
        # stays within the gate even in the tightest curve, bending the straight start into it
        for reach in np.arange(p.init_range, p.ahead + p.init_step, p.init_step):
            self._fit(points, (p.gates[0],), max_arc=float(reach))
        self._fit(points, p.gates)
        return True

    @staticmethod
    def _peaks(h: np.ndarray, bin_size: float, half: float, min_count: int = 8) -> list[float]:
        """Lateral offsets of histogram maxima, suppressing others within 0.2 m."""
        order = np.argsort(-h)
        taken: list[int] = []
        for i in order:
            if h[i] < min_count:
                break
            if all(abs(i - j) * bin_size > 0.2 for j in taken):
                taken.append(int(i))
        out = []
        for i in taken:  # sub-bin centre from the two neighbours
            lo, hi = max(i - 1, 0), min(i + 1, h.size - 1)
            w = h[lo:hi + 1]
            pos = np.arange(lo, hi + 1)
            out.append(float((w * pos).sum() / w.sum()) * bin_size - half + bin_size)
        return sorted(out)

    def _best_hypothesis(self, info: list[tuple[float, int, float, float]]) -> tuple[float, float, float] | None:
        """(centre offset, left width, right width) of the best labelling of the peaks."""
        p = self.p

        def lane_ok(d: float) -> bool:
            return p.min_lane_width <= d <= p.max_lane_width

        def dashed(k: int) -> float:
            """+1 dashed, -1 solid, 0 unknown (too short to see a gap)."""
            _, n, cov, extent = info[k]
            if extent < 0.9:
                return 0.0
            return 1.0 if cov < p.dash_coverage else -1.0

        best, best_score = None, -math.inf
        n = len(info)
        for i in range(n):
            for j in range(i + 1, n):
                d = info[j][0] - info[i][0]
                support = info[i][1] + info[j][1]
                # i right of j (offsets ascend to the left)
                if lane_ok(d):
                    for k in range(j + 1, n):  # right, middle, left
                        d2 = info[k][0] - info[j][0]
                        if lane_ok(d2):
                            score = support + info[k][1] + 1000 + 300 * (dashed(j) - dashed(i) - dashed(k))
                            if score > best_score:
                                best, best_score = (info[j][0], d2, d), score
                    # pair: (middle, left) if i is dashed, or (right, middle) if j is dashed
                    evidence = dashed(j) - dashed(i)
                    if evidence != 0:
                        score = support + 300 * abs(evidence)
                        if evidence > 0 and score > best_score:   # j dashed: j is the middle
                            best, best_score = (info[j][0], p.lane_width, d), score
                        if evidence < 0 and score > best_score:   # i dashed: i is the middle
                            best, best_score = (info[i][0], d, p.lane_width), score
                elif lane_ok(d / 2) and dashed(i) <= 0 and dashed(j) <= 0:
                    score = support
                    if score > best_score:
                        best, best_score = ((info[i][0] + info[j][0]) / 2, d / 2, d / 2), score
        return best

    # -- fit --------------------------------------------------------------------------------
    def _resample(self) -> tuple[np.ndarray, np.ndarray]:
        """Uniform vertices from `behind` to `ahead` of the robot's foot point; extends straight."""
        c = self.centre
        arc = arc_length(c)
        i0 = int(np.argmin(np.einsum("ij,ij->i", c, c)))
        s_robot = arc[i0]
        s_new = s_robot + self._arc
        x = np.interp(s_new, arc, c[:, 0])
        y = np.interp(s_new, arc, c[:, 1])
        t_end = tangents(c[-3:])[-1]
        t_beg = tangents(c[:3])[0]
        over = s_new > arc[-1]
        x[over] = c[-1, 0] + (s_new[over] - arc[-1]) * t_end[0]
        y[over] = c[-1, 1] + (s_new[over] - arc[-1]) * t_end[1]
        under = s_new < 0
        x[under] = c[0, 0] + s_new[under] * t_beg[0]
        y[under] = c[0, 1] + s_new[under] * t_beg[1]
        self.centre = np.column_stack([x, y])
        return self.centre, s_new - s_robot

    def _fit(self, points: np.ndarray, gates: tuple[float, ...], max_arc: float = math.inf) -> RoadEstimate:
        p = self.p
        centre, arc = self._resample()
        nb = self._n_basis
        sel = np.zeros(0, bool)
        k = np.zeros(0, int)
        s = np.zeros(0)
        s_hi = min(arc[-1], max_arc)
        for gate in gates:
            if points.shape[0] == 0:
                break
            t = tangents(centre)
            i = nearest_vertex(centre, t, points, p.spacing)
            ti = t[i]
            rel = points - centre[i]
            s = arc[i] + rel[:, 0] * ti[:, 0] + rel[:, 1] * ti[:, 1]
            n = rel[:, 1] * ti[:, 0] - rel[:, 0] * ti[:, 1]
            wl, wr = self.widths
            k = np.where(n > wl / 2, LEFT, np.where(n < -wr / 2, RIGHT, MIDDLE))
            r = n - np.where(k == LEFT, wl, np.where(k == RIGHT, -wr, 0.0))
            sel = (np.abs(r) < gate) & (s > arc[0]) & (s < s_hi)
            if np.count_nonzero(sel) < p.min_points // 2:
                break
            rs, ss, ks = r[sel], s[sel], k[sel]
            w = np.minimum(1.0, p.huber / np.maximum(np.abs(rs), 1e-9))
            A = np.empty((rs.size, nb + 2))
            A[:, :nb] = bspline_design(ss, arc[0], p.knot_spacing, nb)
            A[:, nb] = ks == LEFT
            A[:, nb + 1] = -(ks == RIGHT).astype(float)
            Aw = A * w[:, None]
            M = Aw.T @ A
            M[:nb, :nb] += self._reg * max(1.0, rs.size / 100.0)
            M[nb, nb] += p.width_prior
            M[nb + 1, nb + 1] += p.width_prior
            sol = np.linalg.solve(M, Aw.T @ rs)
            corr = self._vertex_basis @ sol[:nb]
            self.centre = centre + corr[:, None] * np.column_stack([-t[:, 1], t[:, 0]])
            self.widths = np.clip(self.widths + sol[nb:], p.min_lane_width, p.max_lane_width)
            centre, arc = self._resample()
            self.passes += 1
            if np.abs(corr).max() < p.converged and np.abs(sol[nb:]).max() < p.converged:
                break  # the prediction was already good: a tighter pass would change nothing
        self.widths = self.widths + 0.02 * (p.lane_width - self.widths)  # slow pull to nominal
        est = self._estimate(points, sel, k, s, centre, arc)
        if sel.any() and max_arc == math.inf:
            # beyond the farthest measurement the curve only carries old corrections: continue it
            # straight from there (a curl no data supports must not steer the next frame's gating)
            reach = float(s[sel].max()) + p.knot_spacing
            self.centre = centre[arc <= max(reach, p.knot_spacing)]
        return est

    def _estimate(self, points: np.ndarray, sel: np.ndarray, k: np.ndarray, s: np.ndarray,
                  centre: np.ndarray, arc: np.ndarray) -> RoadEstimate:
        p = self.p
        markings = []
        seen = 0
        total = 0
        for m in (LEFT, MIDDLE, RIGHT):
            mm = sel & (k == m) if sel.size else np.zeros(0, bool)
            pts, ss = points[mm], s[mm]
            if pts.shape[0] < p.min_line_points:
                pts, ss = np.zeros((0, 2)), np.zeros(0)
            else:
                seen += 1
                total += pts.shape[0]
            cov = coverage(ss, float(ss.min()), float(ss.max())) if ss.size else 0.0
            markings.append(MarkingFit(pts, ss, cov))
        found = seen >= 1 and total >= p.min_points
        return RoadEstimate(found, centre.copy(), arc.copy(), float(self.widths[0]), float(self.widths[1]),
                            markings)

    def _identity_doubtful(self, est: RoadEstimate) -> bool:
        """A solid 'middle' beside a dashed 'border' over long stretches means the labels slipped."""
        p = self.p
        mid = est.markings[MIDDLE]
        long_enough = [m.seen and (m.s.max() - m.s.min()) > 1.2 for m in est.markings]
        doubt = False
        if long_enough[MIDDLE] and mid.coverage > 0.9:
            for b in (LEFT, RIGHT):
                if long_enough[b] and est.markings[b].coverage < p.dash_coverage - 0.1:
                    doubt = True
        self.identity_doubt = self.identity_doubt + 1 if doubt else 0
        return self.identity_doubt >= p.identity_frames
