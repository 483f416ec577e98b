% Reference control points of two-point open Hobby paths, computed by MetaPost
% itself. Run (see README.md):  mpost -numbersystem=double -interaction=batchmode hobby_reference.mp
% Writes hobby_reference.txt, one case per line (all numbers as `decimal`, 17
% significant digits, so the inputs read back bit-exactly):
%   given x0 y0 dx0 dy0 x1 y1 dx1 dy1 t0 atleast0 t1 atleast1 c0x c0y c1x c1y
%   curl  x0 y0 dx0 dy0 x1 y1 gamma   t0 atleast0 t1 atleast1 c0x c0y c1x c1y
% `given`: both end directions given; `curl`: direction given at the start,
% free end with {curl gamma} at the end. atleast = 1 means `tension atleast t`.
string fname; fname := "hobby_reference.txt";
path pth;
def tens(expr t, al) = if al = 1: atleast fi t enddef;
def sp(expr x) = decimal x & " " enddef;
def pr(expr z) = sp(xpart z) & sp(ypart z) enddef;
def controls = pr(postcontrol 0 of pth) & pr(precontrol 1 of pth) enddef;

def given_case(expr p, dp, q, dq, ta, aa, tb, ab) =
  pth := p{dp}..tension tens(ta, aa) and tens(tb, ab)..{dq}q;
  write "given " & pr(p) & pr(dp) & pr(q) & pr(dq) & sp(ta) & sp(aa) & sp(tb) & sp(ab)
        & controls to fname;
enddef;

def curl_case(expr p, dp, q, g, ta, aa, tb, ab) =
  pth := p{dp}..tension tens(ta, aa) and tens(tb, ab)..{curl g}q;
  write "curl " & pr(p) & pr(dp) & pr(q) & sp(g) & sp(ta) & sp(aa) & sp(tb) & sp(ab)
        & controls to fname;
enddef;

% Hand-picked cases.
given_case((0,0), (1,2), (10,0), (1,-2), 1, 0, 1, 0);          % C-shaped, tension 1
given_case((0,0), (1,1), (10,0), (1,1), 1, 0, 1, 0);           % S-shaped, tension 1
given_case((0,0), (1,2), (10,0), (1,-2), 1.5, 0, 1.5, 0);      % C-shaped, tension 1.5
given_case((0,0), (1,1), (10,0), (1,1), 0.8, 0, 0.8, 0);       % S-shaped, tension 0.8
given_case((1,2), (0,1), (4,-3), (1,0), 1.3, 0, 0.9, 0);       % unequal tensions
given_case((0,0), (1,0), (10,0), (1,0), 1, 0, 1, 0);           % straight line
given_case((0,0), (-1,0.1), (10,0), (-1,-0.1), 0.75, 0, 0.75, 0); % turn-around: velocity clamp 4
given_case((0,0), dir 60, (10,0), dir -5, 1, 1, 1, 1);         % atleast binds (bounding triangle)
given_case((0,0), dir 60, (10,0), dir -5, 1, 1, 1, 0);         % atleast at the start only
given_case((0,0), dir 60, (10,0), dir -5, 1, 0, 1, 1);         % atleast at the end only
given_case((0,0), dir 40, (10,0), dir -40, 1.2, 1, 1.2, 1);    % atleast that does not bind
given_case((0,0), dir 60, (10,0), dir 5, 1, 1, 1, 1);          % atleast, S-shaped: no triangle
given_case((0.3,-0.2), (0.2,-0.9), (-0.25,0.45), (-0.6,0.1), 1, 0, 1, 0); % hand-scale numbers
curl_case((0,0), (1,2), (10,0), 1, 1, 0, 1, 0);                % free end, curl 1
curl_case((0,0), (1,-0.5), (10,3), 1, 1.4, 0, 1.4, 0);         % free end, tension 1.4
curl_case((0,0), (1,2), (10,0), 2, 1, 0, 1, 0);                % curl 2
curl_case((0,0), (1,2), (10,0), 0, 1, 0, 1, 0);                % curl 0
curl_case((0,0), (1,2), (10,0), 1, 1.1, 0, 2.5, 0);            % unequal tensions
curl_case((0,0), (0.5,2), (10,0), 1, 1, 1, 1, 1);              % free end with atleast
curl_case((0,0), (4,0.5), (10,0), 8, 0.75, 0, 0.75, 0);        % curl ratio clamped at 4

% Seeded random cases.
randomseed := 20261214;
for i = 1 upto 60:
  given_case((uniformdeviate 20 - 10, uniformdeviate 20 - 10), dir uniformdeviate 360,
             (uniformdeviate 20 - 10, uniformdeviate 20 - 10), dir uniformdeviate 360,
             0.75 + uniformdeviate 2.5, if uniformdeviate 1 < 0.3: 1 else: 0 fi,
             0.75 + uniformdeviate 2.5, if uniformdeviate 1 < 0.3: 1 else: 0 fi);
endfor
for i = 1 upto 30:
  curl_case((uniformdeviate 20 - 10, uniformdeviate 20 - 10), dir uniformdeviate 360,
            (uniformdeviate 20 - 10, uniformdeviate 20 - 10), uniformdeviate 3,
            0.75 + uniformdeviate 2.5, if uniformdeviate 1 < 0.3: 1 else: 0 fi,
            0.75 + uniformdeviate 2.5, if uniformdeviate 1 < 0.3: 1 else: 0 fi);
endfor
write EOF to fname;
end
