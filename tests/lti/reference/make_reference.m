## make_reference.m -- reference numbers for tests/lti/octave_reference_test.cc
##
## Generates random continuous-time LTI systems with a self-contained, seeded random
## number generator (MRG32k3a, L'Ecuyer 1999, implemented in exact double arithmetic, so
## the random draws are bit-identical on every Octave version and platform) and records
## what GNU Octave's control package (SLICOT underneath) computes for them:
##
##   H-infinity norm, peak frequency   [n, w] = norm (sys, inf, HINF_TOL)    SLICOT AB13DD
##   poles                              eig (A)                               LAPACK dgeev
##   damping, natural frequency         from eig (A): zeta = -Re p/|p|, wn = |p|
##   Lyapunov                           X = lyap (A', Q)  (A'X + XA + Q = 0)  SLICOT SB03MD
##   margins (SISO loops)               [gm, pm, wg, wp] = margin (L)
##   step response (stable SISO)        [y, t] = step (sys, t)                (c2d zoh + recursion)
##   pole placement                     K = place (A, B, p); eig (A - B K)    SLICOT SB01BD
##
## Every reference is cross-checked inside this script by an independent computation
## (frequency-grid search for the norm, condeig-based error estimate for the poles, a
## Kronecker-product solve for the Lyapunov equation, direct state-space evaluation of
## L(jw) at the margin frequencies, the matrix exponential of [A B; 0 0] t at every step
## sample, eig(A - BK) versus the requested poles). A draw whose reference is not clearly
## more accurate than the C++ test's tolerance is rejected and redrawn, so every number
## in the JSON is trustworthy to well below the tolerance it is compared with.
##
## Usage (from anywhere):   octave-cli tests/lti/reference/make_reference.m
## Writes systems.json and placement.json next to this script. See README.md.

1;

global RNG;

SEED = 20240611;
HINF_TOL = 1e-12;      # tolerance passed to norm (sys, inf, tol); linfnorm uses max (tol, 100*eps)
N_STEP = 201;          # step samples per response

## ---------------------------------------------------------------- random numbers
function rng_init (seed)
  global RNG;
  ## MRG32k3a state: two triples, components in [0, m1) resp. [0, m2), not all zero.
  RNG.s1 = [mod(seed, 4294967087), 12345, 12345];
  RNG.s2 = [mod(floor (seed / 7) + 1, 4294944443), 12345, 12345];
endfunction

function r = exact_mod (x, m)
  r = x - floor (x / m) * m;
  if (r < 0)
    r += m;
  elseif (r >= m)
    r -= m;
  endif
endfunction

function u = urand ()           # uniform in (0, 1)
  global RNG;
  m1 = 4294967087; m2 = 4294944443;
  p1 = exact_mod (1403580 * RNG.s1(2) - 810728 * RNG.s1(1), m1);
  RNG.s1 = [RNG.s1(2), RNG.s1(3), p1];
  p2 = exact_mod (527612 * RNG.s2(3) - 1370589 * RNG.s2(1), m2);
  RNG.s2 = [RNG.s2(2), RNG.s2(3), p2];
  if (p1 > p2)
    u = (p1 - p2) * 2.328306549295727688e-10;
  else
    u = (p1 - p2 + m1) * 2.328306549295727688e-10;
  endif
endfunction

function x = uni (a, b)         # uniform in (a, b)
  x = a + (b - a) * urand ();
endfunction

function k = irand (a, b)       # integer uniform in [a, b]
  k = a + min (floor ((b - a + 1) * urand ()), b - a);
endfunction

function M = nrand (r, c)       # standard normal (Box-Muller), filled column-wise
  M = zeros (r, c);
  for k = 1:(r * c)
    M(k) = sqrt (-2 * log (urand ())) * cos (2 * pi * urand ());
  endfor
endfunction

function Q = rorth (n)          # random orthogonal matrix
  [Q, R] = qr (nrand (n, n));
  Q = Q * diag (sign (diag (R) + (diag (R) == 0)));
endfunction

## ---------------------------------------------------------------- system construction
## poles: column of eigenvalues; complex ones must come as conjugate pairs (either order).
## Returns the real block-diagonal matrix with 2x2 blocks [s w; -w s].
function L = real_block (poles)
  n = numel (poles);
  L = zeros (n);
  k = 1;
  while (k <= n)
    p = poles(k);
    if (imag (p) == 0)
      L(k, k) = real (p);
      k += 1;
    else
      s = real (p); w = abs (imag (p));
      L(k:k+1, k:k+1) = [s, w; -w, s];
      k += 2;
    endif
  endwhile
endfunction

## A = V L V^-1 with V = Q1 diag(10.^u) Q2, u uniform in (0, log10 (vcond)).
function [A, V] = similar (L, vcond)
  n = rows (L);
  if (vcond <= 1)
    V = rorth (n);
    A = V * L * V';
  else
    s = 10 .^ (log10 (vcond) * arrayfun (@(k) urand (), 1:n));
    V = rorth (n) * diag (s) * rorth (n);
    A = V * L / V;
  endif
endfunction

## Random pole set of order n. opts fields: wmin, wmax (natural-frequency range, log-
## uniform), zmin, zmax (damping of complex pairs, log-uniform), pcomplex (probability that
## the next slot is a pair).
function p = random_poles (n, o)
  p = zeros (n, 1);
  k = 1;
  while (k <= n)
    wn = 10 ^ uni (log10 (o.wmin), log10 (o.wmax));
    if (k < n && urand () < o.pcomplex)
      z = 10 ^ uni (log10 (o.zmin), log10 (o.zmax));
      pr = -z * wn; pi_ = wn * sqrt (1 - z^2);
      p(k) = complex (pr, pi_); p(k+1) = complex (pr, -pi_);
      k += 2;
    else
      p(k) = -wn;
      k += 1;
    endif
  endwhile
endfunction

## ---------------------------------------------------------------- reference checks
function s = sigma_at (A, B, C, D, w)
  n = rows (A);
  if (isinf (w))
    G = D;
  elseif (n == 0)
    G = D;
  else
    G = C * ((1i * w * eye (n) - A) \ B) + D;
  endif
  s = max (svd (G));
endfunction

## Independent check of the H-infinity norm: sigma_max at the reported peak equals the
## norm, and no point of a dense grid (plus every pole's frequency) exceeds it.
## Also decides whether the peak frequency is unique and sharp enough to be compared.
function [ok, unique_sharp, gridmax, s_at] = check_hinf (A, B, C, D, nrm, wpk)
  p = eig (A);
  wp = abs (p);
  wlo = max (min (wp), 1e-8) / 1e3; whi = max (max (wp), 1e-8) * 1e3;
  w = [0, logspace(log10 (wlo), log10 (whi), 4000), abs(imag(p))', wp'];
  for k = 1:numel (p)                # resolve every resonance
    if (imag (p(k)) > 0)
      w = [w, abs(imag (p(k))) * (1 + linspace (-20, 20, 81) * max (-real (p(k)) / abs (p(k)), 1e-14))];
    endif
  endfor
  w = sort (w(w >= 0));
  sg = arrayfun (@(x) sigma_at (A, B, C, D, x), w);
  sinf = max (svd (D));
  gridmax = max ([sg, sinf]);
  s_at = sigma_at (A, B, C, D, wpk);
  ## 1e-9: ten times below the test's 1e-8; evaluating sigma_max next to a resonance of
  ## damping zeta is itself only accurate to about eps cond(V) / zeta (1e-10 at zeta = 1e-6).
  ok = (abs (s_at - nrm) <= 1e-9 * nrm) && (gridmax <= nrm * (1 + 1e-9));
  ## unique: no other local maximum of the grid within 1e-3 of the norm outside a 1e-3
  ## relative neighbourhood of the peak; sharp: sigma drops by > 1e-10 relative at
  ## w (1 +- 1e-6), so that both solvers pin the frequency to far better than 1e-6.
  unique_sharp = false;
  if (isfinite (wpk) && wpk > 0)
    far = abs (w - wpk) > 1e-3 * wpk;
    ismax = [false, sg(2:end-1) >= sg(1:end-2) & sg(2:end-1) >= sg(3:end), false];
    ismax(end) = sg(end) >= sinf * (1 - 1e-12) && sg(end) > sg(end-1);
    uniq = ! any (far & ismax & (sg > nrm * (1 - 1e-3))) && sinf < nrm * (1 - 1e-3);
    drop = nrm - max (sigma_at (A, B, C, D, wpk * (1 + 1e-6)), sigma_at (A, B, C, D, wpk * (1 - 1e-6)));
    unique_sharp = uniq && (drop > 1e-10 * nrm);
  endif
endfunction

## Worst relative error estimate of eig for this A: eps ||A||_F kappa_i / |p_i| with
## kappa_i = min (condeig_i, cond (V)) (V the eigenvector basis the system was built with;
## condeig alone is meaningless for the semisimple repeated eigenvalues).
function e = pole_error_estimate (A, V)
  [~, lam, c] = condeig (A);
  if (! isempty (V))
    c = min (c(:), cond (V));
  endif
  p = diag (lam);
  e = max (eps * norm (A, "fro") * c ./ max (abs (p), realmin));
endfunction

## Independent Lyapunov solve (Kronecker form) and residual of Octave's X.
function [relres, relkron] = check_lyap (A, Q, X)
  n = rows (A);
  R = A' * X + X * A + Q;
  relres = norm (R, "fro") / (2 * norm (A, "fro") * norm (X, "fro") + norm (Q, "fro"));
  K = kron (eye (n), A') + kron (A', eye (n));
  Xk = reshape (K \ (-Q(:)), n, n);
  Xk = (Xk + Xk') / 2;
  relkron = norm (Xk - X, "fro") / norm (X, "fro");
endfunction

## Step response by the matrix exponential of the augmented matrix at every sample.
function y = step_expm (A, B, C, D, t)
  n = rows (A);
  y = zeros (numel (t), 1);
  M = [A, B; zeros(1, n + 1)];
  for k = 1:numel (t)
    E = expm (M * t(k));
    y(k) = C * E(1:n, n+1) + D;
  endfor
endfunction

## ---------------------------------------------------------------- JSON text
function s = json_num (x)
  if (isnan (x))
    s = '"NaN"';
  elseif (isinf (x))
    if (x > 0) s = '"Infinity"'; else s = '"-Infinity"'; endif
  else
    s = sprintf ("%.17g", x);
  endif
endfunction

function s = json_vec (v)
  v = v(:).';
  c = arrayfun (@json_num, v, "uniformoutput", false);
  s = ["[", strjoin(c, ", "), "]"];
endfunction

function s = json_mat (M)              # row-major nested arrays; 0 x m / n x 0 become [] plus shape
  rows_ = cell (1, rows (M));
  for r = 1:rows (M)
    rows_{r} = json_vec (M(r, :));
  endfor
  s = sprintf ('{"rows": %d, "cols": %d, "data": [%s]}', rows (M), columns (M), strjoin (rows_, ", "));
endfunction

function s = json_cvec (v)
  s = sprintf ('{"re": %s, "im": %s}', json_vec (real (v)), json_vec (imag (v)));
endfunction

function reject_reason (cat, why)
  printf ("  rejected %s draw: %s\n", cat, why); fflush (stdout);
endfunction

function s = ifelse_str (b)
  if (b) s = "true"; else s = "false"; endif
endfunction

function s = json_str (x)
  s = ['"', x, '"'];
endfunction

## sort poles as the C++ Poles() does: by real part, then imaginary part
function p = sort_poles (p)
  p = p(:);
  [~, idx] = sortrows ([real(p), imag(p)]);
  p = p(idx);
endfunction

## ---------------------------------------------------------------- main
pkg load control;
here = fileparts (mfilename ("fullpath"));
if (isempty (here))
  here = pwd ();
endif
rng_init (SEED);

## categories: name, count, how many of them SISO (the rest 1-3 in/out)
cats = {
  "random",         16, 6;
  "lightly_damped",  8, 3;
  "near_axis",       8, 3;
  "repeated",        8, 3;
  "wide_range",      6, 2;
  "unstable",        5, 1;
  "siso_loop",      14, 14;
};

entries = {};
counts = struct ();
nrej = 0;
for ci = 1:rows (cats)
  cat = cats{ci, 1}; ncat = cats{ci, 2}; nsiso = cats{ci, 3};
  k = 0;
  while (k < ncat)
    siso = k < nsiso;
    if (siso) nu = 1; ny = 1; else nu = irand (1, 3); ny = irand (1, 3); if (nu == 1 && ny == 1) ny = 2; endif; endif
    o = struct ("wmin", 0.1, "wmax", 100, "zmin", 0.05, "zmax", 0.9, "pcomplex", 0.6);
    vcond = 10;
    hasD = urand () < 0.5;
    switch (cat)
      case "random"
        n = irand (1, 30);
        p = random_poles (n, o);
      case "lightly_damped"
        n = irand (2, 30);
        sp = [];
        for j = 1:min (irand (1, 3), floor (n / 2))   # 1-3 lightly damped pairs
          z = 10 ^ uni (-4, -3); wn = 10 ^ uni (-1, 2);
          q = complex (-z * wn, wn * sqrt (1 - z^2));
          sp = [sp; q; conj(q)];
        endfor
        p = [sp; random_poles(n - numel (sp), o)];
      case "near_axis"
        n = irand (2, 30);
        sp = [];
        for j = 1:min (irand (1, 2), floor (n / 2))   # Re p = -(1e-6 .. 1e-4) |p|
          z = 10 ^ uni (-6, -4); wn = 10 ^ uni (-1, 2);
          q = complex (-z * wn, wn * sqrt (1 - z^2));
          sp = [sp; q; conj(q)];
        endfor
        p = [sp; random_poles(n - numel (sp), o)];
        vcond = 3;
      case "repeated"
        ## a real pole repeated 2-4 times, a pair repeated twice plus a pair 1e-3 (relative)
        ## away from it, or a real pole 1e-3 away from the repeated one. Semisimple: the
        ## block-diagonal form has separate 1x1 / 2x2 blocks with equal values.
        n = irand (2, 30);
        nr = min (n, irand (2, 4));
        pr_ = -10 ^ uni (-1, 1.5);
        sp = repmat (pr_, nr, 1);
        if (n - nr >= 4)
          wn = 10 ^ uni (-1, 1.5); z = uni (0.05, 0.5);
          q = complex (-z * wn, wn * sqrt (1 - z^2));
          sp = [sp; q; conj(q); q; conj(q)];
          if (n - nr >= 6)
            q2 = q * (1 + 1e-3);
            sp = [sp; q2; conj(q2)];
          endif
        elseif (n - nr >= 1)
          sp = [sp; pr_ * (1 + 1e-3)];
        endif
        p = [sp; random_poles(n - numel (sp), o)];
        vcond = 3;
      case "wide_range"
        n = irand (4, 30);
        o.wmin = 1e-2; o.wmax = 1e3;
        p = [-o.wmin; -o.wmax; random_poles(n - 2, o)];   # make sure the range is spanned
        vcond = 1;
      case "unstable"
        n = irand (2, 20);
        sp = uni (0.05, 5);                    # one real unstable pole
        if (n >= 4 && urand () < 0.5)          # sometimes an unstable pair too
          wn = 10 ^ uni (-0.5, 1); z = uni (0.05, 0.5);
          q = complex (z * wn, wn * sqrt (1 - z^2));
          sp = [sp; q; conj(q)];
        endif
        p = [sp; random_poles(n - numel (sp), o)];
      case "siso_loop"
        ## a slow real pole (0.01 .. 0.05 rad/s, "almost an integrator") keeps |L| > 1 at low
        ## frequency so that a gain crossover exists; the rest 0.5 .. 20 rad/s
        ## Most of them (10 of 14) in series with two real lags (see below), so that the
        ## relative degree is >= 3 and the phase crosses -180 deg.
        n = irand (2, 8);
        if (k >= 4) n = max (n, 4) - 2; endif
        o.wmin = 0.5; o.wmax = 20; o.zmin = 0.2; o.zmax = 0.9; o.pcomplex = 0.4;
        p = [-10 ^ uni(-2, -1.3); random_poles(n - 1, o)];
        hasD = false;
    endswitch
    p = p(:);
    L = real_block (p);
    [A, V] = similar (L, vcond);
    B = nrand (n, nu);
    C = nrand (ny, n);
    D = hasD * nrand (ny, nu);
    if (strcmp (cat, "siso_loop") && k >= 4)
      ## series with a / (s + a) and b / (s + b), b = (1.5 .. 3) a, a = 1 .. 10 rad/s
      a = 10 ^ uni (0, 1); b = a * uni (1.5, 3);
      A = [A, zeros(n, 2); a * C, -a, 0; zeros(1, n), b, -b];
      B = [B; 0; 0];
      C = [zeros(1, n), 0, 1];
      p = [p; -a; -b];
      n += 2;
      V = [];                  # eigenvector basis unknown: condeig alone bounds the error
    endif

    ## margins: scale the loop so that it has one phase crossover with a gain margin in
    ## (1.5, 8), or (for a few) no phase crossover at all; accept only if closed loop stable
    ## and both crossings are unique.
    mrg = [];
    if (strcmp (cat, "siso_loop"))
      w = logspace (-3, 4, 20000);
      G = arrayfun (@(x) C * ((1i * x * eye (n) - A) \ B), w);
      re = real (G); im = imag (G);
      xing = find (im(1:end-1) .* im(2:end) < 0 & re(1:end-1) < 0);
      if (numel (xing) >= 1)
        gmt = 10 ^ uni (log10 (1.5), log10 (8));
        kscale = 1 / (gmt * max (abs (G(xing))));
      else
        kscale = 1 / max (abs (G)) * 10 ^ uni (0.1, 1);   # |L| crosses 1 somewhere
      endif
      C = C * kscale;
      G = G * kscale;
      gx = find ((abs (G(1:end-1)) - 1) .* (abs (G(2:end)) - 1) < 0);
      px = find (imag (G(1:end-1)) .* imag (G(2:end)) < 0 & real (G(1:end-1)) < 0);
      clstable = all (real (eig (A - B * C)) < 0);
      if (numel (gx) != 1 || numel (px) > 1 || ! clstable)
        nrej += 1; reject_reason (cat, "loop crossings"); continue;
      endif
      sysL = ss (A, B, C, D);
      [gm, pm, wg, wpm] = margin (sysL);
      ## independent check by direct evaluation of L(jw)
      if (isfinite (gm))
        Lg = C * ((1i * wg * eye (n) - A) \ B);
        okg = abs (imag (Lg)) <= 1e-10 * abs (Lg) && real (Lg) < 0 && abs (1 / abs (Lg) - gm) <= 1e-10 * gm;
      else
        okg = isempty (px);
      endif
      Lp = C * ((1i * wpm * eye (n) - A) \ B);
      okp = abs (abs (Lp) - 1) <= 1e-10 && abs (180 + angle (Lp) * 180 / pi - pm) <= 1e-8 * abs (pm);
      if (! okg || ! okp || pm <= 5 || pm >= 175)
        nrej += 1; reject_reason (cat, "margin check"); continue;
      endif
      mrg = [gm, pm, wg, wpm];
    endif

    sys = ss (A, B, C, D);
    pe = eig (A);
    if (pole_error_estimate (A, V) > 1e-10)     # eig might not be accurate to 1e-9 relative
      nrej += 1; reject_reason (cat, sprintf ("pole error estimate %g", pole_error_estimate (A, V))); continue;
    endif
    stable = all (real (pe) < 0);
    if (stable != ! strcmp (cat, "unstable"))
      nrej += 1; reject_reason (cat, "stability"); continue;
    endif
    [nrm, wpk] = norm (sys, inf, HINF_TOL);
    if (stable)
      [okh, sharp, gmax, s_at] = check_hinf (A, B, C, D, nrm, wpk);
      if (! okh)
        nrej += 1; reject_reason (cat, sprintf ("hinf check: norm %.17g sigma(peak)/norm-1 %g gridmax/norm-1 %g", nrm, s_at / nrm - 1, gmax / nrm - 1));
        continue;
      endif
      hinf = nrm; linf = nrm;
    else
      hinf = Inf; linf = nrm; sharp = false;  # AB13DD returns the L-infinity norm here
    endif

    ## Lyapunov (stable systems only: the solution is then unique and SPD)
    lyapdat = [];
    if (stable)
      M = nrand (n, n);
      Q = M * M' + n * eye (n);
      Q = (Q + Q') / 2;
      [X, scale] = lyap (A', Q);
      [relres, relkron] = check_lyap (A, Q, X);
      if (scale != 1 || relres > 1e-13 || relkron > 1e-9)
        nrej += 1; reject_reason (cat, sprintf ("lyap scale %g res %g kron %g", scale, relres, relkron)); continue;
      endif
      lyapdat = struct ("Q", Q, "X", X, "relres", relres, "relkron", relkron);
    endif

    ## step response for stable SISO systems
    stepdat = [];
    if (stable && nu == 1 && ny == 1)
      tf = 8 / min (abs (pe));
      t = linspace (0, tf, N_STEP);
      [y, to] = step (sys, t);
      y = y(:); to = to(:);
      if (numel (to) != N_STEP || max (abs (to - t(:))) > 1e-12 * tf)
        error ("step returned an unexpected time grid: %d points, max dev %g, tf %g", numel (to), max (abs (to(1:min(end,N_STEP)) - t(1:min(end,N_STEP))(:))), tf);
      endif
      ye = step_expm (A, B, C, D, to);
      scale_y = max (abs (y));
      if (max (abs (ye - y)) > 1e-10 * scale_y)
        nrej += 1; reject_reason (cat, sprintf ("step crosscheck %g", max (abs (ye - y)) / scale_y)); continue;
      endif
      stepdat = struct ("t_final", tf, "t", to, "y", y, "scale", scale_y, "crosscheck", max (abs (ye - y)) / scale_y);
    endif

    k += 1;
    id = sprintf ("%s_%02d", cat, k);
    ps = sort_poles (pe);
    wn = abs (ps); zeta = -real (ps) ./ wn;
    zeta(wn == 0) = -1;

    e = {};
    e{end+1} = sprintf ('"id": %s', json_str (id));
    e{end+1} = sprintf ('"category": %s', json_str (cat));
    e{end+1} = sprintf ('"nx": %d, "nu": %d, "ny": %d', n, nu, ny);
    e{end+1} = sprintf ('"A": %s', json_mat (A));
    e{end+1} = sprintf ('"B": %s', json_mat (B));
    e{end+1} = sprintf ('"C": %s', json_mat (C));
    e{end+1} = sprintf ('"D": %s', json_mat (D));
    e{end+1} = sprintf ('"design_poles": %s', json_cvec (sort_poles (p)));
    e{end+1} = sprintf ('"stable": %s', ifelse_str (stable));
    e{end+1} = sprintf ('"hinf": {"norm": %s, "peak_frequency": %s, "tol": %s, "peak_unique_sharp": %s, "linf_norm_ab13dd": %s}', ...
                        json_num (hinf), json_num (wpk), json_num (HINF_TOL), ifelse_str (sharp), json_num (linf));
    e{end+1} = sprintf ('"poles": %s', json_cvec (ps));
    e{end+1} = sprintf ('"pole_error_estimate": %s', json_num (pole_error_estimate (A, V)));
    e{end+1} = sprintf ('"damping": %s', json_vec (zeta));
    e{end+1} = sprintf ('"natural_frequency": %s', json_vec (wn));
    if (! isempty (lyapdat))
      e{end+1} = sprintf ('"lyapunov": {"Q": %s, "X": %s, "octave_relative_residual": %s, "kronecker_relative_difference": %s}', ...
                          json_mat (lyapdat.Q), json_mat (lyapdat.X), json_num (lyapdat.relres), json_num (lyapdat.relkron));
    endif
    if (! isempty (stepdat))
      e{end+1} = sprintf ('"step": {"t_final": %s, "n_points": %d, "t": %s, "y": %s, "scale": %s, "expm_crosscheck": %s}', ...
                          json_num (stepdat.t_final), N_STEP, json_vec (stepdat.t), json_vec (stepdat.y), json_num (stepdat.scale), json_num (stepdat.crosscheck));
    endif
    if (! isempty (mrg))
      e{end+1} = sprintf ('"margins": {"gain_margin": %s, "phase_margin_deg": %s, "gain_margin_frequency": %s, "phase_margin_frequency": %s, "closed_loop_stable": true}', ...
                          json_num (mrg(1)), json_num (mrg(2)), json_num (mrg(3)), json_num (mrg(4)));
    endif
    entries{end+1} = ["    {", strjoin(e, ",\n     "), "}"];
    printf ("%-20s n=%2d nu=%d ny=%d hinf=%-12.6g wpk=%-10.4g sharp=%d\n", id, n, nu, ny, hinf, wpk, sharp);
    fflush (stdout);
  endwhile
endfor

v = ver ("control");
hdr = sprintf (['{\n  "generator": "tests/lti/reference/make_reference.m",\n  "octave_version": %s,\n', ...
                '  "control_version": %s,\n  "seed": %d,\n  "rng": "MRG32k3a (self-contained)",\n', ...
                '  "hinf_tol": %s,\n  "rejected_draws": %d,\n'], ...
               json_str (OCTAVE_VERSION), json_str (v.Version), SEED, json_num (HINF_TOL), nrej);
fid = fopen (fullfile (here, "systems.json"), "w");
fprintf (fid, "%s", hdr);
fprintf (fid, '  "systems": [\n%s\n  ]\n}\n', strjoin (entries, ",\n"));
fclose (fid);
printf ("systems.json: %d systems, %d rejected draws\n", numel (entries), nrej);

## ---------------------------------------------------------------- pole placement
pentries = {};
k = 0; nrej_p = 0;
NPLACE = 16;
while (k < NPLACE)
  if (k < 6) m = 1; else m = irand (2, 3); endif
  n = irand (max (2, m), 10);
  A = nrand (n, n);
  B = nrand (n, m);
  if (rank (ctrb (A, B)) < n || cond (ctrb (A, B)) > 1e8)
    nrej_p += 1; continue;
  endif
  o = struct ("wmin", 0.5, "wmax", 5, "zmin", 0.2, "zmax", 0.9, "pcomplex", 0.5);
  p = random_poles (n, o);
  K = place (A, B, p);
  pa = eig (A - B * K);
  ## achieved vs requested, matched greedily
  pr = p; err = 0;
  for j = 1:n
    [d, idx] = min (abs (pr - pa(j)));
    err = max (err, d / abs (pa(j)));
    pr(idx) = Inf;
  endfor
  if (err > 1e-9)
    nrej_p += 1; continue;
  endif
  k += 1;
  id = sprintf ("place_%02d", k);
  e = {};
  e{end+1} = sprintf ('"id": %s', json_str (id));
  e{end+1} = sprintf ('"nx": %d, "nu": %d', n, m);
  e{end+1} = sprintf ('"A": %s', json_mat (A));
  e{end+1} = sprintf ('"B": %s', json_mat (B));
  e{end+1} = sprintf ('"poles": %s', json_cvec (sort_poles (p)));
  e{end+1} = sprintf ('"achieved_poles": %s', json_cvec (sort_poles (pa)));
  e{end+1} = sprintf ('"achieved_max_relative_error": %s', json_num (err));
  if (m == 1)
    e{end+1} = sprintf ('"K": %s', json_mat (K));
  endif
  pentries{end+1} = ["    {", strjoin(e, ",\n     "), "}"];
  printf ("%-10s n=%2d m=%d err=%.3g\n", id, n, m, err);
endwhile
hdr = sprintf (['{\n  "generator": "tests/lti/reference/make_reference.m",\n  "octave_version": %s,\n', ...
                '  "control_version": %s,\n  "seed": %d,\n  "rng": "MRG32k3a (self-contained)",\n', ...
                '  "rejected_draws": %d,\n'], json_str (OCTAVE_VERSION), json_str (v.Version), SEED, nrej_p);
fid = fopen (fullfile (here, "placement.json"), "w");
fprintf (fid, "%s", hdr);
fprintf (fid, '  "cases": [\n%s\n  ]\n}\n', strjoin (pentries, ",\n"));
fclose (fid);
printf ("placement.json: %d cases, %d rejected draws\n", numel (pentries), nrej_p);
