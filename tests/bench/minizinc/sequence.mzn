% The fastest sequence of an assembly with costs (docs/learning.md, "Costs"), as an
% independent check of Heed's dynamic programme (tests/bench/optimum_peer.cpp writes the
% data, tests/bench/minizinc_peer.py compares). Costs are integers in milliseconds.
include "inverse.mzn";

int: n;                                % parts
set of int: P = 1..n;
array[P] of int: manip;                % expected milliseconds of each part's recipe
array[P] of int: start;                % setup of a part done first (travel from home)
array[P, P] of int: setup;             % setup of part t right after part p (travel, tool change)
int: m;                                % hard precedence pairs
array[1..m] of P: pre_before;
array[1..m] of P: pre_after;

array[P] of var P: order;              % order[k]: the part done k-th
array[P] of var P: pos;                % pos[t]: when part t is done
constraint inverse(order, pos);
constraint forall(k in 1..m)(pos[pre_before[k]] < pos[pre_after[k]]);

var int: total = sum(manip) + start[order[1]] + sum(k in 2..n)(setup[order[k - 1], order[k]]);
solve :: int_search(order, input_order, indomain_min) minimize total;

output ["total=\(total)\n", "order=\(order)\n"];
