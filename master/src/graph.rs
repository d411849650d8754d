//! The dependency graph over `(component, variable)` nodes, its strongly connected components
//! (Tarjan), the algebraic loops, the exchange levels and the Gauss-Seidel component order.
//!
//! Nodes are the two ends of every connection. Edges:
//! - a connection edge `a.y -> b.u` for every connection;
//! - a feedthrough edge `b.u -> b.y` when output `b.y` (a connection source) depends directly on
//!   input `b.u` (ModelStructure `dependencies`; an absent attribute means "all inputs").
//!
//! A value can only travel through the graph within one time instant along these edges, so a
//! strongly connected component with more than one node is an **algebraic loop**. (A single
//! node cannot loop onto itself: connections go output -> input and feedthrough input -> output.)
//!
//! ## Gauss-Seidel order
//!
//! Rule: component `A` must be stepped before component `B` when an output of `A` feeds an input
//! of `B` on which some *connected* output of `B` depends directly (outputs that feed nothing,
//! such as a plant's acceleration kept for the results, impose no order). Then, when `B` is stepped, the inputs
//! that its outputs pass straight through already carry values at the END of the step, so the
//! outputs that `B` hands on are consistent at that time. Components whose outputs have no direct
//! feedthrough have no incoming constraint and come first (a plant whose outputs are states is
//! stepped before the controller that feeds it). Inputs without feedthrough impose no order:
//! whether they see the start-of-step or end-of-step value only changes the explicit/implicit
//! flavour of the coupling, not its consistency. Where the constraints form a cycle (an algebraic
//! loop, or feedthrough chains crossing in both directions), the components of the cycle keep their
//! declaration order; ties are always broken by declaration order, so the order is deterministic.
//! The exchange that follows every step restores consistency at the communication point in any
//! case; the order only decides which values the components integrate with.

use std::collections::{BTreeSet, VecDeque};

use crate::system::{ResolvedSystem, VarId};

/// Whether a node is a connection source (output) or destination (input).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NodeKind {
    /// An output that feeds at least one connection.
    Output,
    /// A connected input.
    Input,
}

/// A node of the dependency graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Node {
    /// The variable.
    pub var: VarId,
    /// Output or input.
    pub kind: NodeKind,
}

/// An algebraic loop: a strongly connected component through direct feedthrough.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AlgebraicLoop {
    /// Node indices of the loop, ascending.
    pub nodes: Vec<usize>,
    /// One cycle through the loop, e.g. `a.y -> b.u -> b.y -> a.u -> a.y`, followed by the full
    /// variable list when the loop has more variables than this cycle.
    pub description: String,
    /// Names of all variables of the loop, `component.variable`.
    pub variables: Vec<String>,
}

/// The dependency graph of a resolved system.
#[derive(Debug, Clone)]
pub struct DependencyGraph {
    /// Nodes: all connection sources and destinations.
    pub nodes: Vec<Node>,
    /// Adjacency lists (successors), by node index.
    pub successors: Vec<Vec<usize>>,
    /// Strongly connected components in topological order (sources first).
    pub sccs: Vec<Vec<usize>>,
    /// SCC index of each node.
    pub scc_of: Vec<usize>,
    /// Exchange level of each SCC (see [`DependencyGraph::level`]).
    pub scc_level: Vec<usize>,
    /// The algebraic loops.
    pub loops: Vec<AlgebraicLoop>,
    /// For each loop (same index as `loops`), its SCC index.
    pub loop_scc: Vec<usize>,
    names: Vec<String>,
}

impl DependencyGraph {
    /// Builds the graph of a resolved system.
    pub fn new(system: &ResolvedSystem) -> DependencyGraph {
        let mut nodes: Vec<Node> = Vec::new();
        let mut index = std::collections::HashMap::new();
        let mut node_of = |var: VarId, kind: NodeKind, nodes: &mut Vec<Node>| -> usize {
            *index.entry(var).or_insert_with(|| {
                nodes.push(Node { var, kind });
                nodes.len() - 1
            })
        };
        let mut edges: Vec<(usize, usize)> = Vec::new();
        for c in &system.connections {
            let a = node_of(c.from, NodeKind::Output, &mut nodes);
            let b = node_of(c.to, NodeKind::Input, &mut nodes);
            // A delayed link delivers what was sent earlier: no edge within the instant.
            if !c.delayed {
                edges.push((a, b));
            }
        }
        // Feedthrough edges inside each component (nodes grouped by component, so the cost is
        // linear in the system size for components of bounded size).
        let mut by_component: Vec<Vec<usize>> = vec![Vec::new(); system.components.len()];
        for (i, u) in nodes.iter().enumerate() {
            by_component[u.var.component].push(i);
        }
        for group in &by_component {
            for &i in group {
                let u = nodes[i];
                if u.kind != NodeKind::Input {
                    continue;
                }
                for &j in group {
                    let y = nodes[j];
                    if y.kind == NodeKind::Output
                        && system
                            .description(u.var.component)
                            .depends_directly(y.var.variable, u.var.variable)
                    {
                        edges.push((i, j));
                    }
                }
            }
        }
        let mut successors = vec![Vec::new(); nodes.len()];
        for (a, b) in edges {
            successors[a].push(b);
        }
        for s in &mut successors {
            s.sort_unstable();
            s.dedup();
        }
        let names: Vec<String> = nodes.iter().map(|n| system.name(n.var)).collect();

        let mut sccs = tarjan_scc(&successors);
        sccs.reverse(); // Tarjan emits sinks first.
        for s in &mut sccs {
            s.sort_unstable();
        }
        let mut scc_of = vec![0; nodes.len()];
        for (k, s) in sccs.iter().enumerate() {
            for &n in s {
                scc_of[n] = k;
            }
        }

        // Levels, in topological order of the SCCs.
        let mut predecessors = vec![Vec::new(); nodes.len()];
        for (a, succ) in successors.iter().enumerate() {
            for &b in succ {
                predecessors[b].push(a);
            }
        }
        let mut node_level = vec![0usize; nodes.len()];
        let mut scc_level = vec![0usize; sccs.len()];
        for (k, scc) in sccs.iter().enumerate() {
            let single_input = scc.len() == 1 && nodes[scc[0]].kind == NodeKind::Input;
            let mut level = 0;
            for &n in scc {
                for &p in &predecessors[n] {
                    if scc_of[p] == k {
                        continue;
                    }
                    let candidate = if single_input { node_level[p] } else { node_level[p] + 1 };
                    level = level.max(candidate);
                }
            }
            scc_level[k] = level;
            for &n in scc {
                node_level[n] = level;
            }
        }

        let mut loops = Vec::new();
        let mut loop_scc = Vec::new();
        for (k, scc) in sccs.iter().enumerate() {
            if scc.len() > 1 {
                loops.push(describe_loop(scc, &successors, &nodes, &names));
                loop_scc.push(k);
            }
        }

        DependencyGraph {
            nodes,
            successors,
            sccs,
            scc_of,
            scc_level,
            loops,
            loop_scc,
            names,
        }
    }

    /// `component.variable` of node `n`.
    pub fn name(&self, n: usize) -> &str {
        &self.names[n]
    }

    /// Exchange level of node `n`.
    ///
    /// An output (or a loop) has level 0 when nothing outside it feeds it within the time
    /// instant, else one more than the highest level of what feeds it; an input has the level of
    /// its source. In the exchange, the outputs of level `k` are read after the inputs of level
    /// `k - 1` have been set.
    pub fn level(&self, n: usize) -> usize {
        self.scc_level[self.scc_of[n]]
    }

    /// The loop (index into `loops`) that node `n` belongs to, if any.
    pub fn loop_of(&self, n: usize) -> Option<usize> {
        let k = self.scc_of[n];
        self.loop_scc.iter().position(|&s| s == k)
    }

    /// The highest level of any node (0 for an empty graph).
    pub fn max_level(&self) -> usize {
        self.scc_level.iter().copied().max().unwrap_or(0)
    }

    /// The Gauss-Seidel component order (see the module documentation for the rule).
    pub fn component_order(&self, system: &ResolvedSystem) -> Vec<usize> {
        let n = system.components.len();
        let mut succ = vec![BTreeSet::new(); n];
        let connected_outputs: std::collections::HashSet<VarId> = system.connections.iter().map(|k| k.from).collect();
        for c in &system.connections {
            let (a, b) = (c.from.component, c.to.component);
            if a == b || c.delayed {
                continue;
            }
            let d = system.description(b);
            // Only outputs of B that are themselves connected matter: an unconnected output
            // with direct feedthrough (a plant's acceleration, say) does not make B's step
            // depend on A's newest values, and counting it would create false cycles.
            let connected = |o: usize| {
                connected_outputs.contains(&VarId {
                    component: b,
                    variable: o,
                })
            };
            let feeds_through = d.variables.iter().enumerate().any(|(o, v)| {
                v.causality == crate::slave::Causality::Output && d.depends_directly(o, c.to.variable) && connected(o)
            });
            if feeds_through {
                succ[a].insert(b);
            }
        }
        let succ: Vec<Vec<usize>> = succ.into_iter().map(|s| s.into_iter().collect()).collect();
        // Condense cycles, then order the condensation topologically, smallest declaration
        // index first among the ready ones.
        let sccs = tarjan_scc(&succ);
        let mut scc_of = vec![0; n];
        for (k, s) in sccs.iter().enumerate() {
            for &c in s {
                scc_of[c] = k;
            }
        }
        let m = sccs.len();
        let mut indegree = vec![0usize; m];
        let mut csucc = vec![BTreeSet::new(); m];
        for (a, s) in succ.iter().enumerate() {
            for &b in s {
                if scc_of[a] != scc_of[b] && csucc[scc_of[a]].insert(scc_of[b]) {
                    indegree[scc_of[b]] += 1;
                }
            }
        }
        let key = |k: usize| sccs[k].iter().copied().min().unwrap_or(0);
        let mut ready: BTreeSet<(usize, usize)> = (0..m).filter(|&k| indegree[k] == 0).map(|k| (key(k), k)).collect();
        let mut order = Vec::with_capacity(n);
        while let Some(&(_, k)) = ready.iter().next() {
            ready.remove(&(key(k), k));
            let mut members = sccs[k].clone();
            members.sort_unstable();
            order.extend(members);
            for &s in &csucc[k] {
                indegree[s] -= 1;
                if indegree[s] == 0 {
                    ready.insert((key(s), s));
                }
            }
        }
        order
    }
}

fn describe_loop(scc: &[usize], successors: &[Vec<usize>], nodes: &[Node], names: &[String]) -> AlgebraicLoop {
    let in_scc = |n: usize| scc.binary_search(&n).is_ok();
    let start = scc
        .iter()
        .copied()
        .find(|&n| nodes[n].kind == NodeKind::Output)
        .unwrap_or(scc[0]);
    // Shortest cycle through `start` (breadth-first search back to it).
    let mut parent = vec![usize::MAX; nodes.len()];
    let mut queue = VecDeque::from([start]);
    let mut last = None;
    'search: while let Some(n) = queue.pop_front() {
        for &s in &successors[n] {
            if !in_scc(s) {
                continue;
            }
            if s == start {
                last = Some(n);
                break 'search;
            }
            if parent[s] == usize::MAX && s != start {
                parent[s] = n;
                queue.push_back(s);
            }
        }
    }
    let mut cycle = Vec::new();
    let mut n = last.unwrap_or(start);
    while n != start {
        cycle.push(n);
        n = parent[n];
    }
    cycle.push(start);
    cycle.reverse();
    cycle.push(start);
    let mut description = cycle
        .iter()
        .map(|&n| names[n].as_str())
        .collect::<Vec<_>>()
        .join(" -> ");
    let variables: Vec<String> = scc.iter().map(|&n| names[n].clone()).collect();
    if cycle.len() - 1 < scc.len() {
        description.push_str(&format!(
            " (the loop has {} variables: {})",
            scc.len(),
            variables.join(", ")
        ));
    }
    AlgebraicLoop {
        nodes: scc.to_vec(),
        description,
        variables,
    }
}

/// Tarjan's strongly connected components, iterative (no recursion depth limit).
///
/// Returns the components in reverse topological order (a component is emitted after every
/// component reachable from it).
pub fn tarjan_scc(successors: &[Vec<usize>]) -> Vec<Vec<usize>> {
    const UNVISITED: usize = usize::MAX;
    let n = successors.len();
    let mut index = vec![UNVISITED; n];
    let mut lowlink = vec![0; n];
    let mut on_stack = vec![false; n];
    let mut stack = Vec::new();
    let mut result = Vec::new();
    let mut next = 0;
    // Call stack of (node, next successor position).
    let mut calls: Vec<(usize, usize)> = Vec::new();
    for root in 0..n {
        if index[root] != UNVISITED {
            continue;
        }
        calls.push((root, 0));
        index[root] = next;
        lowlink[root] = next;
        next += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&mut (v, ref mut pos)) = calls.last_mut() {
            if let Some(&w) = successors[v].get(*pos) {
                *pos += 1;
                if index[w] == UNVISITED {
                    index[w] = next;
                    lowlink[w] = next;
                    next += 1;
                    stack.push(w);
                    on_stack[w] = true;
                    calls.push((w, 0));
                } else if on_stack[w] {
                    lowlink[v] = lowlink[v].min(index[w]);
                }
                continue;
            }
            calls.pop();
            if let Some(&(parent, _)) = calls.last() {
                lowlink[parent] = lowlink[parent].min(lowlink[v]);
            }
            if lowlink[v] == index[v] {
                let mut component = Vec::new();
                loop {
                    let w = stack.pop().expect("tarjan stack");
                    on_stack[w] = false;
                    component.push(w);
                    if w == v {
                        break;
                    }
                }
                result.push(component);
            }
        }
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(mut v: Vec<Vec<usize>>) -> Vec<Vec<usize>> {
        for s in &mut v {
            s.sort_unstable();
        }
        v.sort();
        v
    }

    #[test]
    fn tarjan_finds_cycles_and_orders_sinks_first() {
        // 0 -> 1 -> 2 -> 0, 2 -> 3, 3 -> 4, 4 -> 3, 5 alone
        let g = vec![vec![1], vec![2], vec![0, 3], vec![4], vec![3], vec![]];
        let sccs = tarjan_scc(&g);
        assert_eq!(sorted(sccs.clone()), vec![vec![0, 1, 2], vec![3, 4], vec![5]]);
        let pos = |n: usize| sccs.iter().position(|s| s.contains(&n)).unwrap();
        assert!(pos(3) < pos(0), "sink component first");
    }

    #[test]
    fn tarjan_handles_a_long_chain_without_recursion() {
        let n = 200_000;
        let g: Vec<Vec<usize>> = (0..n).map(|i| if i + 1 < n { vec![i + 1] } else { vec![0] }).collect();
        let sccs = tarjan_scc(&g);
        assert_eq!(sccs.len(), 1);
        assert_eq!(sccs[0].len(), n);
    }
}
