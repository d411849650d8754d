//! The execution plan: every name resolved to value-reference batches and bus slots, once.
//!
//! The bus has one slot per connection source (an output feeding one or more inputs). Each
//! component gets, per exchange stage, the batches of inputs it sets and outputs it reads; per
//! algebraic loop, the batches of the loop's inputs and outputs; and the batches of its recorded
//! variables. Nothing here is looked up by name while the simulation runs.

use std::collections::HashMap;

use crate::graph::{DependencyGraph, NodeKind};
use crate::link::Link;
use crate::observer::{Column, RecordFilter};
use crate::slave::{Causality, Value, ValueReference, VariableType};
use crate::system::{LinearTransformation, ResolvedSystem};

/// A batch of variables of one type of one component, read or written with one call.
#[derive(Debug, Clone)]
pub(crate) struct Batch {
    pub vtype: VariableType,
    pub vrs: Vec<ValueReference>,
    /// Bus slots (for exchange batches) or record columns (for record batches).
    pub slots: Vec<usize>,
    /// For input batches: the component owning each source slot.
    pub src_comp: Vec<usize>,
    /// For input batches: the transformation of each connection.
    pub transforms: Vec<LinearTransformation>,
    /// For input batches: whether the value comes through one of the component's links.
    pub links: Vec<LinkUse>,
}

/// How an input item uses a link of its component (index into [`CompPlan::links`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LinkUse {
    /// A plain connection.
    None,
    /// The value delivered by the link.
    Data(u32),
    /// The link's status (1.0 up, 0.0 down).
    Status(u32),
}

impl Batch {
    fn new(vtype: VariableType) -> Self {
        Batch {
            vtype,
            vrs: Vec::new(),
            slots: Vec::new(),
            src_comp: Vec::new(),
            transforms: Vec::new(),
            links: Vec::new(),
        }
    }

    pub fn len(&self) -> usize {
        self.vrs.len()
    }
}

/// One item before batching.
#[derive(Debug, Clone, Copy)]
struct Item {
    vtype: VariableType,
    vr: ValueReference,
    slot: usize,
    src_comp: usize,
    transform: LinearTransformation,
    link: LinkUse,
}

fn batches(items: &[Item]) -> Vec<Batch> {
    let mut out: Vec<Batch> = Vec::new();
    for t in [VariableType::Real, VariableType::Integer, VariableType::Boolean] {
        let mut b = Batch::new(t);
        for it in items.iter().filter(|i| i.vtype == t) {
            b.vrs.push(it.vr);
            b.slots.push(it.slot);
            b.src_comp.push(it.src_comp);
            b.transforms.push(it.transform);
            b.links.push(it.link);
        }
        if !b.vrs.is_empty() {
            out.push(b);
        }
    }
    out
}

/// Per-component part of the plan.
#[derive(Debug, Clone)]
pub(crate) struct CompPlan {
    pub name: String,
    pub step_multiple: u64,
    pub start_values: Vec<(ValueReference, Value)>,
    pub can_save_state: bool,
    pub can_interpolate_inputs: bool,
    /// Indexed by stage: inputs set at the start of the stage.
    pub stage_sets: Vec<Vec<Batch>>,
    /// Indexed by stage: outputs read in the stage.
    pub stage_gets: Vec<Vec<Batch>>,
    /// Per loop index (into [`Plan::loops`]) this component takes part in.
    pub loop_sets: Vec<(usize, Vec<Batch>)>,
    pub loop_gets: Vec<(usize, Vec<Batch>)>,
    /// Every connected input (Gauss-Seidel: set before the component's step).
    pub all_sets: Vec<Batch>,
    /// Every connection source of the component (Gauss-Seidel: read after its step).
    pub all_gets: Vec<Batch>,
    /// The bus slots this component owns (its connection sources).
    pub own_slots: Vec<usize>,
    /// Recorded variables; `slots` are column indices.
    pub record: Vec<Batch>,
    /// Largest batch, for scratch buffers.
    pub max_batch: usize,
    /// The links this component receives through: (index into the system's links, source
    /// bus slot, transformation of the connection, value reference of the input).
    pub links: Vec<(usize, usize, LinearTransformation, ValueReference)>,
    /// The run-time models of those links at their initial state (see [`Plan::attach_links`]).
    pub link_models: Vec<Link>,
}

/// An algebraic loop in the plan.
#[derive(Debug, Clone)]
pub(crate) struct LoopPlan {
    /// `a.y -> b.u -> b.y -> a.u -> a.y`.
    pub description: String,
    /// Bus slots of the loop's outputs, ascending.
    pub out_slots: Vec<usize>,
}

/// The whole plan.
#[derive(Debug, Clone)]
pub(crate) struct Plan {
    pub comps: Vec<CompPlan>,
    pub slot_type: Vec<VariableType>,
    pub slot_name: Vec<String>,
    pub slot_comp: Vec<usize>,
    /// Number of exchange stages (highest level + 2).
    pub stage_count: usize,
    pub loops: Vec<LoopPlan>,
    /// Loops to solve in each stage (by level).
    pub loops_at_stage: Vec<Vec<usize>>,
    pub columns: Vec<Column>,
    /// Whether some link has a delay (then the exchange ends with a sampling pass).
    pub delayed_links: bool,
}

impl Plan {
    /// Builds the run-time link models on the grid `t0 + k step`; a delay or period that is
    /// not a whole number of steps is an error naming the link.
    pub fn attach_links(
        &mut self,
        system: &ResolvedSystem,
        t0: crate::time::Ticks,
        step: crate::time::Ticks,
    ) -> Result<(), crate::system::SystemError> {
        for comp in &mut self.comps {
            comp.link_models.clear();
            for &(li, _, _, _) in &comp.links {
                let l = &system.links[li];
                let model =
                    Link::new(&l.spec, &l.name, t0, step).map_err(|message| crate::system::SystemError::Link {
                        connection: l.name.replace("->", " -> "),
                        origin: l.spec.origin.clone(),
                        message,
                    })?;
                comp.link_models.push(model);
            }
        }
        Ok(())
    }

    pub fn new(system: &ResolvedSystem, graph: &DependencyGraph, record: &RecordFilter) -> Plan {
        // One slot per source node, in node order.
        let mut slot_of_node = vec![usize::MAX; graph.nodes.len()];
        let mut slot_type = Vec::new();
        let mut slot_name = Vec::new();
        let mut slot_comp = Vec::new();
        for (n, node) in graph.nodes.iter().enumerate() {
            if node.kind == NodeKind::Output {
                slot_of_node[n] = slot_type.len();
                let d = system.description(node.var.component);
                slot_type.push(d.variables[node.var.variable].variable_type);
                slot_name.push(graph.name(n).to_string());
                slot_comp.push(node.var.component);
            }
        }
        let node_index: HashMap<crate::system::VarId, usize> =
            graph.nodes.iter().enumerate().map(|(i, n)| (n.var, i)).collect();
        let node_of = |v: crate::system::VarId| *node_index.get(&v).expect("every connection end is a node");
        let mut incoming: Vec<Vec<usize>> = vec![Vec::new(); system.components.len()];
        for (k, conn) in system.connections.iter().enumerate() {
            incoming[conn.to.component].push(k);
        }
        let link_of: HashMap<usize, usize> = system
            .links
            .iter()
            .enumerate()
            .map(|(li, l)| (l.connection, li))
            .collect();
        let delayed_links = system.connections.iter().any(|c| c.delayed);
        let stage_count = graph.max_level() + 2;
        let loops: Vec<LoopPlan> = graph
            .loops
            .iter()
            .map(|l| {
                let mut out_slots: Vec<usize> = l
                    .nodes
                    .iter()
                    .filter(|&&n| graph.nodes[n].kind == NodeKind::Output)
                    .map(|&n| slot_of_node[n])
                    .collect();
                out_slots.sort_unstable();
                LoopPlan {
                    description: l.description.clone(),
                    out_slots,
                }
            })
            .collect();
        let mut loops_at_stage = vec![Vec::new(); stage_count];
        for (li, &scc) in graph.loop_scc.iter().enumerate() {
            loops_at_stage[graph.scc_level[scc]].push(li);
        }

        let mut columns = Vec::new();
        let mut comps = Vec::with_capacity(system.components.len());
        for (c, comp) in system.components.iter().enumerate() {
            let d = system.description(c);
            let mut stage_set_items = vec![Vec::new(); stage_count];
            let mut stage_get_items = vec![Vec::new(); stage_count];
            let mut loop_set_items: Vec<(usize, Vec<Item>)> = Vec::new();
            let mut loop_get_items: Vec<(usize, Vec<Item>)> = Vec::new();
            let mut all_set_items = Vec::new();
            let mut all_get_items = Vec::new();
            let mut own_slots = Vec::new();
            let push_loop =
                |list: &mut Vec<(usize, Vec<Item>)>, l: usize, it: Item| match list.iter_mut().find(|(x, _)| *x == l) {
                    Some((_, v)) => v.push(it),
                    None => list.push((l, vec![it])),
                };
            let mut links = Vec::new();
            for &k in &incoming[c] {
                let conn = &system.connections[k];
                let n_in = node_of(conn.to);
                let n_out = node_of(conn.from);
                let mut it = Item {
                    vtype: conn.variable_type,
                    vr: d.variables[conn.to.variable].value_reference,
                    slot: slot_of_node[n_out],
                    src_comp: conn.from.component,
                    transform: conn.transform,
                    link: LinkUse::None,
                };
                let mut group = vec![];
                if let Some(&li) = link_of.get(&k) {
                    let local = u32::try_from(links.len()).expect("fewer than 2^32 links");
                    links.push((li, it.slot, conn.transform, it.vr));
                    it.link = LinkUse::Data(local);
                    group.push(it);
                    if let Some(sv) = system.links[li].status {
                        group.push(Item {
                            vr: d.variables[sv.variable].value_reference,
                            link: LinkUse::Status(local),
                            transform: LinearTransformation::IDENTITY,
                            ..it
                        });
                    }
                } else {
                    group.push(it);
                }
                for it in group {
                    all_set_items.push(it);
                    match graph.loop_of(n_in) {
                        Some(l) => push_loop(&mut loop_set_items, l, it),
                        None => stage_set_items[graph.level(n_in) + 1].push(it),
                    }
                }
            }
            for (n, node) in graph.nodes.iter().enumerate() {
                if node.kind != NodeKind::Output || node.var.component != c {
                    continue;
                }
                let it = Item {
                    vtype: d.variables[node.var.variable].variable_type,
                    vr: d.variables[node.var.variable].value_reference,
                    slot: slot_of_node[n],
                    src_comp: c,
                    transform: LinearTransformation::IDENTITY,
                    link: LinkUse::None,
                };
                own_slots.push(slot_of_node[n]);
                all_get_items.push(it);
                match graph.loop_of(n) {
                    Some(l) => push_loop(&mut loop_get_items, l, it),
                    None => stage_get_items[graph.level(n)].push(it),
                }
            }
            let mut record_items = Vec::new();
            for v in &d.variables {
                let full = format!("{}.{}", comp.name, v.name);
                if record.accepts(&full, v.causality) && v.causality != Causality::Independent {
                    record_items.push(Item {
                        vtype: v.variable_type,
                        vr: v.value_reference,
                        slot: columns.len(),
                        src_comp: c,
                        transform: LinearTransformation::IDENTITY,
                        link: LinkUse::None,
                    });
                    columns.push(Column {
                        name: full,
                        variable_type: v.variable_type,
                        causality: v.causality,
                        unit: v.unit.clone(),
                    });
                }
            }
            let stage_sets: Vec<Vec<Batch>> = stage_set_items.iter().map(|i| batches(i)).collect();
            let stage_gets: Vec<Vec<Batch>> = stage_get_items.iter().map(|i| batches(i)).collect();
            let loop_sets: Vec<(usize, Vec<Batch>)> = loop_set_items.iter().map(|(l, i)| (*l, batches(i))).collect();
            let loop_gets: Vec<(usize, Vec<Batch>)> = loop_get_items.iter().map(|(l, i)| (*l, batches(i))).collect();
            let all_sets = batches(&all_set_items);
            let all_gets = batches(&all_get_items);
            let record = batches(&record_items);
            let max_batch = all_sets
                .iter()
                .chain(&all_gets)
                .chain(&record)
                .map(Batch::len)
                .max()
                .unwrap_or(0);
            comps.push(CompPlan {
                name: comp.name.clone(),
                step_multiple: u64::from(comp.step_multiple),
                start_values: comp.start_values.clone(),
                can_save_state: d.can_save_state,
                can_interpolate_inputs: d.can_interpolate_inputs,
                stage_sets,
                stage_gets,
                loop_sets,
                loop_gets,
                all_sets,
                all_gets,
                own_slots,
                record,
                max_batch,
                links,
                link_models: Vec::new(),
            });
        }
        Plan {
            comps,
            slot_type,
            slot_name,
            slot_comp,
            stage_count,
            loops,
            loops_at_stage,
            columns,
            delayed_links,
        }
    }
}
