//! `tern fleet`: writes the system file of a fleet of N AUVs in consensus formation (seed 003
//! sec. 4.2): per vehicle an `auv3` plant and a `consensus` controller, the neighbour links of a
//! communication graph (with delay, sampling, loss and switching as Tern link annotations), and
//! a virtual leader (a `path` FMU with constant speed) linked to some vehicles.
//!
//! Graph convention: vertex 0 is the virtual leader, vehicles are 1..N. An edge `j -> i` means
//! vehicle `i` receives `varpi_j`, `varpi_dot_j` (weight `a_ij` in `i`'s law). The built-in
//! topologies are undirected (both directions): `ring`, `line`, `star` (vehicle 1 the hub) and
//! `complete`. An edge-list FILE has one edge per line, `#` starts a comment:
//!
//! ```text
//! 1 2          # undirected edge 1 -- 2, weight 1
//! 2 > 3 0.5    # directed: 3 receives from 2, weight 0.5
//! 0 > 1        # the leader feeds vehicle 1 (replaces --leader-to)
//! ```

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Most neighbour slots of the consensus controller (`nbr_varpi[1..8]`).
pub const MAX_NEIGHBOURS: usize = 8;

/// Plant outputs read by the controller (same names on both sides).
pub const PLANT_TO_CONTROLLER: [&str; 6] = ["p[1]", "p[2]", "euler[3]", "nu[1]", "nu[2]", "nu[6]"];
/// Controller outputs driving the plant.
pub const CONTROLLER_TO_PLANT: [&str; 2] = ["tau[1]", "tau[6]"];

/// The command-line options of `tern fleet`.
#[derive(Debug, Clone, clap::Args)]
pub struct FleetArgs {
    /// Number of vehicles.
    #[arg(long, default_value_t = 5)]
    pub vehicles: usize,
    /// Communication graph: ring, line, star, complete, or an edge-list file.
    #[arg(long, default_value = "ring")]
    pub topology: String,
    /// Transport delay of every neighbour and leader link [s] (a multiple of the step).
    #[arg(long, default_value_t = 0.0)]
    pub delay: f64,
    /// Sampling period of the links [s] (default: every step).
    #[arg(long)]
    pub period: Option<f64>,
    /// Packet-loss probability of the neighbour links.
    #[arg(long, default_value_t = 0.0)]
    pub loss: f64,
    /// Seed of the loss processes.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Time-varying topology: the neighbour edges are split in two groups that are switched
    /// off in alternate windows of this length [s] (leader links stay on).
    #[arg(long)]
    pub switch_every: Option<f64>,
    /// Consensus law: sign (fixed/switching topology) or delayed.
    #[arg(long, default_value = "sign", value_parser = ["sign", "delayed"])]
    pub law: String,
    /// Path of the virtual leader: line (due north) or circle.
    #[arg(long, default_value = "line", value_parser = ["line", "circle"])]
    pub path: String,
    /// Circle radius [m].
    #[arg(long, default_value_t = 40.0)]
    pub radius: f64,
    /// Speed of the virtual leader along the path [m/s].
    #[arg(long, default_value_t = 0.5)]
    pub leader_speed: f64,
    /// Vehicles linked to the virtual leader (comma-separated, 1-based).
    #[arg(long, default_value = "1")]
    pub leader_to: String,
    /// Formation: abreast (a line across the path) or v.
    #[arg(long, default_value = "abreast", value_parser = ["abreast", "v"])]
    pub formation: String,
    /// Distance between neighbouring formation slots [m].
    #[arg(long, default_value_t = 4.0)]
    pub spacing: f64,
    /// Ocean current north,east [m/s] on every plant (e.g. 0.3,0).
    #[arg(long)]
    pub current: Option<String>,
    /// Stop time written as the DefaultExperiment [s] (also the end of the switch schedule).
    #[arg(long, default_value_t = 100.0)]
    pub stop_time: f64,
    /// Extra controller parameter for every vehicle, name=value (repeatable).
    #[arg(long = "ctrl-param", value_name = "NAME=VALUE")]
    pub ctrl_params: Vec<String>,
    /// Output .ssd file.
    #[arg(long, short, default_value = "fleet.ssd")]
    pub output: PathBuf,
    /// Folder holding auv3.fmu, consensus.fmu and path.fmu.
    #[arg(long, default_value = "dist/fmu")]
    pub fmu_dir: PathBuf,
}

/// A directed edge: `to` receives from `from` (0 = the leader) with weight `w`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// Sender (0: leader).
    pub from: usize,
    /// Receiver (1..=N).
    pub to: usize,
    /// Weight a_ij > 0.
    pub w: f64,
}

/// The graph: neighbour edges and leader edges.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Graph {
    /// Edges between vehicles.
    pub edges: Vec<Edge>,
    /// Leader edges (`from == 0`); `None` when the topology does not say (use --leader-to).
    pub leader: Option<Vec<Edge>>,
}

fn both(edges: &mut Vec<Edge>, a: usize, b: usize) {
    edges.push(Edge { from: a, to: b, w: 1.0 });
    edges.push(Edge { from: b, to: a, w: 1.0 });
}

/// Builds a named topology or reads an edge-list file.
pub fn topology(name: &str, n: usize) -> Result<Graph, String> {
    let mut g = Graph::default();
    match name {
        "ring" => {
            for i in 1..=n {
                let j = i % n + 1;
                if j != i && !(n == 2 && i == 2) {
                    both(&mut g.edges, i, j);
                }
            }
        }
        "line" => (1..n).for_each(|i| both(&mut g.edges, i, i + 1)),
        "star" => (2..=n).for_each(|i| both(&mut g.edges, 1, i)),
        "complete" => {
            for i in 1..=n {
                for j in i + 1..=n {
                    both(&mut g.edges, i, j);
                }
            }
        }
        file => {
            let text = std::fs::read_to_string(file)
                .map_err(|e| format!("--topology {file}: not ring, line, star, complete, nor a readable file: {e}"))?;
            g = parse_edges(&text, Path::new(file), n)?;
        }
    }
    Ok(g)
}

/// Parses the edge-list format (see the module documentation).
pub fn parse_edges(text: &str, file: &Path, n: usize) -> Result<Graph, String> {
    let mut g = Graph::default();
    for (k, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let at = |m: String| format!("{}:{}: {m}", file.display(), k + 1);
        let tokens: Vec<&str> = line.split_whitespace().collect();
        let (a, directed, b, w) = match tokens.as_slice() {
            [a, ">", b] => (*a, true, *b, None),
            [a, ">", b, w] => (*a, true, *b, Some(*w)),
            [a, b] => (*a, false, *b, None),
            [a, b, w] => (*a, false, *b, Some(*w)),
            _ => return Err(at(format!("expected 'i j [w]' or 'i > j [w]', got '{line}'"))),
        };
        let vertex = |s: &str| -> Result<usize, String> {
            match s.parse::<usize>() {
                Ok(v) if v <= n => Ok(v),
                _ => Err(at(format!("'{s}' is not a vertex 0..={n} (0 = leader)"))),
            }
        };
        let (a, b) = (vertex(a)?, vertex(b)?);
        let w = match w {
            None => 1.0,
            Some(s) => match s.parse::<f64>() {
                Ok(x) if x.is_finite() && x > 0.0 => x,
                _ => return Err(at(format!("weight '{s}' must be a number > 0"))),
            },
        };
        if a == b {
            return Err(at(format!("self-loop {a} -- {b}")));
        }
        if b == 0 {
            return Err(at("the leader (0) receives nothing: write '0 > i'".into()));
        }
        let mut push = |from: usize, to: usize| {
            let e = Edge { from, to, w };
            if from == 0 {
                g.leader.get_or_insert_with(Vec::new).push(e);
            } else {
                g.edges.push(e);
            }
        };
        if a == 0 {
            push(0, b);
        } else {
            push(a, b);
            if !directed {
                push(b, a);
            }
        }
    }
    Ok(g)
}

fn fmt_f(x: f64) -> String {
    let s = format!("{x:?}");
    if s == "-0.0" { "0.0".into() } else { s }
}

/// Path geometry used for the initial placement: point and unit tangent at arc length `w`.
fn path_point(args: &FleetArgs, w: f64) -> ([f64; 2], [f64; 2]) {
    match args.path.as_str() {
        "circle" => {
            let r = args.radius;
            let th = w / r; // phase0 = 0, clockwise (heading increases), centre at the origin
            ([r * th.cos(), r * th.sin()], [-th.sin(), th.cos()])
        }
        _ => ([w, 0.0], [1.0, 0.0]),
    }
}

fn path_params(args: &FleetArgs) -> Vec<(String, String)> {
    let mut p = Vec::new();
    let int = |v: i32| format!("<ssv:Integer value=\"{v}\"/>");
    let real = |v: f64| format!("<ssv:Real value=\"{}\"/>", fmt_f(v));
    match args.path.as_str() {
        "circle" => {
            p.push(("path_shape".into(), int(1)));
            p.push(("path_radius".into(), real(args.radius)));
            p.push(("path_clockwise".into(), "<ssv:Boolean value=\"true\"/>".into()));
        }
        _ => {
            p.push(("path_shape".into(), int(0)));
            for (i, d) in [1.0, 0.0, 0.0].iter().enumerate() {
                p.push((format!("path_direction[{}]", i + 1), real(*d)));
            }
        }
    }
    for i in 1..=3 {
        p.push((format!("path_origin[{i}]"), real(0.0)));
    }
    p
}

fn component(out: &mut String, name: &str, source: &str, params: &[(String, String)]) {
    let _ = writeln!(
        out,
        "      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"{source}\">"
    );
    if !params.is_empty() {
        out.push_str("        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>\n");
        let _ = writeln!(
            out,
            "          <ssv:ParameterSet version=\"1.0\" name=\"{name}\"><ssv:Parameters>"
        );
        for (k, v) in params {
            let _ = writeln!(out, "            <ssv:Parameter name=\"{k}\">{v}</ssv:Parameter>");
        }
        out.push_str("          </ssv:Parameters></ssv:ParameterSet>\n");
        out.push_str("        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n");
    }
    out.push_str("      </ssd:Component>\n");
}

fn connection(out: &mut String, a: &str, ya: &str, b: &str, ub: &str, link: Option<&str>) {
    let head = format!(
        "      <ssd:Connection startElement=\"{a}\" startConnector=\"{ya}\" endElement=\"{b}\" endConnector=\"{ub}\""
    );
    match link {
        None => {
            let _ = writeln!(out, "{head}/>");
        }
        Some(l) => {
            let _ = writeln!(
                out,
                "{head}>\n        <ssd:Annotations><ssc:Annotation type=\"org.tern.link\">{l}</ssc:Annotation></ssd:Annotations>\n      </ssd:Connection>"
            );
        }
    }
}

/// The `<tern:Link>` element of one link, or `None` for a plain connection.
fn link_xml(
    delay: f64,
    period: Option<f64>,
    loss: f64,
    seed: u64,
    status: Option<&str>,
    switches: &[(f64, bool)],
) -> Option<String> {
    if delay == 0.0 && period.is_none() && loss == 0.0 && status.is_none() && switches.is_empty() {
        return None;
    }
    let mut s = String::from("<tern:Link xmlns:tern=\"urn:tern:link:1\"");
    if delay != 0.0 {
        let _ = write!(s, " delay=\"{}\"", fmt_f(delay));
    }
    if let Some(p) = period {
        let _ = write!(s, " period=\"{}\"", fmt_f(p));
    }
    if loss != 0.0 {
        let _ = write!(s, " loss=\"{}\" seed=\"{seed}\"", fmt_f(loss));
    }
    if let Some(st) = status {
        let _ = write!(s, " status=\"{st}\"");
    }
    if switches.is_empty() {
        s.push_str("/>");
    } else {
        s.push('>');
        for (t, on) in switches {
            let _ = write!(s, "<tern:Switch time=\"{}\" on=\"{on}\"/>", fmt_f(*t));
        }
        s.push_str("</tern:Link>");
    }
    Some(s)
}

/// The relative path from folder `from` to `to` (both made absolute first); the absolute path
/// of `to` when they share nothing but the root.
fn relative(from: &Path, to: &Path) -> PathBuf {
    let abs = |p: &Path| {
        let p = if p.is_absolute() {
            p.to_path_buf()
        } else {
            std::env::current_dir().unwrap_or_default().join(p)
        };
        std::fs::canonicalize(&p).unwrap_or(p)
    };
    let (a, b) = (abs(from), abs(to));
    let ac: Vec<_> = a.components().collect();
    let bc: Vec<_> = b.components().collect();
    let common = ac.iter().zip(&bc).take_while(|(x, y)| x == y).count();
    if common <= 1 {
        return b; // nothing in common but the root: the absolute path
    }
    let mut r = PathBuf::new();
    for _ in common..ac.len() {
        r.push("..");
    }
    for c in &bc[common..] {
        r.push(c);
    }
    r
}

/// The switch schedule of edge number `e` of `count` (undirected pairs in order): in window k
/// = 1, 2, ... (the time [k S, (k + 1) S)) the pair number (k - 1) mod count is down, all others
/// up; window 0 has every edge up. One edge down at a time keeps a ring (or any 2-edge-connected
/// graph) connected to the leader at all times.
pub fn switch_schedule(every: f64, e: usize, count: usize, stop: f64) -> Vec<(f64, bool)> {
    let mut s = Vec::new();
    let mut k = 1 + e;
    while (k as f64) * every < stop {
        s.push((k as f64 * every, false));
        s.push(((k + 1) as f64 * every, true));
        k += count;
    }
    s
}

/// Whether every vehicle receives (through a chain of `edges`) from the leader.
fn reaches_all(n: usize, edges: &[Edge], leader: &[Edge]) -> Option<usize> {
    let mut seen = vec![false; n + 1];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        for e in edges.iter().chain(leader).filter(|e| e.from == v) {
            if !seen[e.to] {
                seen[e.to] = true;
                stack.push(e.to);
            }
        }
    }
    (1..=n).find(|&i| !seen[i])
}

/// Builds the SSD text.
pub fn build(args: &FleetArgs) -> Result<String, String> {
    let n = args.vehicles;
    if n == 0 {
        return Err("--vehicles must be at least 1".into());
    }
    for (what, v) in [("--delay", args.delay), ("--loss", args.loss)] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(format!("{what} {v} must be >= 0"));
        }
    }
    if args.loss > 1.0 {
        return Err(format!("--loss {} must be at most 1", args.loss));
    }
    if let Some(s) = args.switch_every
        && !(s.is_finite() && s > 0.0)
    {
        return Err(format!("--switch-every {s} must be > 0"));
    }
    let graph = topology(&args.topology, n)?;
    let leader_edges = match &graph.leader {
        Some(l) => l.clone(),
        None => {
            let mut v = Vec::new();
            for t in args.leader_to.split(',').map(str::trim).filter(|t| !t.is_empty()) {
                let i = t
                    .parse::<usize>()
                    .ok()
                    .filter(|&i| (1..=n).contains(&i))
                    .ok_or_else(|| format!("--leader-to: '{t}' is not a vehicle 1..={n}"))?;
                v.push(Edge { from: 0, to: i, w: 1.0 });
            }
            v
        }
    };
    if leader_edges.is_empty() {
        return Err("no vehicle is linked to the virtual leader (--leader-to or '0 > i' lines)".into());
    }
    // Neighbour slots per receiver, in edge order.
    let mut slots: Vec<Vec<Edge>> = vec![Vec::new(); n + 1];
    for e in &graph.edges {
        if slots[e.to].iter().any(|x| x.from == e.from) {
            continue;
        }
        slots[e.to].push(*e);
    }
    if let Some((i, s)) = slots.iter().enumerate().find(|(_, s)| s.len() > MAX_NEIGHBOURS) {
        return Err(format!(
            "vehicle {i} has {} neighbours; the consensus controller has {MAX_NEIGHBOURS} slots (nbr_varpi[1..{MAX_NEIGHBOURS}])",
            s.len()
        ));
    }
    let current: Option<(f64, f64)> = match &args.current {
        None => None,
        Some(c) => {
            let parts: Vec<f64> = c
                .split(',')
                .map(|x| x.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| format!("--current '{c}': expected north[,east] in m/s"))?;
            match parts.as_slice() {
                [a] => Some((*a, 0.0)),
                [a, b] => Some((*a, *b)),
                _ => return Err(format!("--current '{c}': expected north[,east] in m/s")),
            }
        }
    };
    let out_dir = args
        .output
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let fmu = |id: &str| {
        relative(out_dir, &args.fmu_dir)
            .join(format!("{id}.fmu"))
            .display()
            .to_string()
    };
    let (auv3, consensus, path) = (fmu("auv3"), fmu("consensus"), fmu("path"));
    let name = args
        .output
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "fleet".into());
    let real = |v: f64| format!("<ssv:Real value=\"{}\"/>", fmt_f(v));
    let law = if args.law == "delayed" { 1 } else { 0 };

    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        s,
        "<!-- Generated by tern fleet --vehicles {n} --topology {} --delay {} --law {} --path {}: seed 003 sec. 4.2 consensus formation -->",
        args.topology, args.delay, args.law, args.path
    );
    s.push_str(
        "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n",
    );
    s.push_str("    xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n");
    s.push_str("    xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"\n");
    let _ = writeln!(s, "    name=\"{name}\" version=\"1.0\">");
    let _ = writeln!(s, "  <ssd:System name=\"{name}\">\n    <ssd:Elements>");
    let path_p = path_params(args);
    let mut leader_p = path_p.clone();
    leader_p.push(("U_p".into(), real(args.leader_speed)));
    component(&mut s, "leader", &path, &leader_p);
    let centre = (n as f64 + 1.0) / 2.0;
    for (i, my_slots) in slots.iter().enumerate().skip(1) {
        let d = i as f64 - centre;
        let (l1, l2) = match args.formation.as_str() {
            "v" => (-d.abs() * args.spacing, d * args.spacing),
            _ => (0.0, d * args.spacing),
        };
        // Staggered start: behind the slot by 2..6 m, 1 m to the left, path parameter behind.
        let behind = 2.0 + 2.0 * ((i - 1) % 3) as f64;
        let varpi0 = -(((i - 1) % 4) as f64);
        let (p, t) = path_point(args, 0.0);
        let nrm = [-t[1], t[0]];
        let x = p[0] + (l1 - behind) * t[0] + (l2 - 1.0) * nrm[0];
        let y = p[1] + (l1 - behind) * t[1] + (l2 - 1.0) * nrm[1];
        let psi = t[1].atan2(t[0]);
        let mut plant = vec![
            ("p0[1]".into(), real(x)),
            ("p0[2]".into(), real(y)),
            ("euler0[3]".into(), real(psi)),
        ];
        if let Some((cn, ce)) = current {
            plant.push(("v_c[1]".into(), real(cn)));
            plant.push(("v_c[2]".into(), real(ce)));
        }
        component(&mut s, &format!("auv{i}"), &auv3, &plant);
        let mut ctrl = path_p.clone();
        ctrl.push(("l[1]".into(), real(l1)));
        ctrl.push(("l[2]".into(), real(l2)));
        ctrl.push(("law".into(), format!("<ssv:Integer value=\"{law}\"/>")));
        ctrl.push(("varpi0".into(), real(varpi0)));
        ctrl.push(("beta".into(), real(args.leader_speed + 0.5)));
        let a0 = leader_edges.iter().find(|e| e.to == i).map_or(0.0, |e| e.w);
        ctrl.push(("a0".into(), real(a0)));
        for k in 1..=MAX_NEIGHBOURS {
            let w = my_slots.get(k - 1).map_or(0.0, |e| e.w);
            ctrl.push((format!("a[{k}]"), real(w)));
        }
        for p in &args.ctrl_params {
            let (k, v) = p
                .split_once('=')
                .ok_or_else(|| format!("--ctrl-param '{p}': expected name=value"))?;
            let v = if let Ok(x) = v.trim().parse::<i32>()
                && !v.contains('.')
            {
                format!("<ssv:Integer value=\"{x}\"/>")
            } else {
                let x: f64 = v
                    .trim()
                    .parse()
                    .map_err(|_| format!("--ctrl-param '{p}': not a number"))?;
                real(x)
            };
            ctrl.retain(|(name, _)| name != k);
            ctrl.push((k.to_owned(), v));
        }
        component(&mut s, &format!("ctrl{i}"), &consensus, &ctrl);
    }
    s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for i in 1..=n {
        let (a, c) = (format!("auv{i}"), format!("ctrl{i}"));
        for v in PLANT_TO_CONTROLLER {
            connection(&mut s, &a, v, &c, v, None);
        }
        for v in CONTROLLER_TO_PLANT {
            connection(&mut s, &c, v, &a, v, None);
        }
    }
    // Undirected pairs (both directions switch together), in order of appearance.
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for e in &graph.edges {
        let p = (e.from.min(e.to), e.from.max(e.to));
        if !pairs.contains(&p) {
            pairs.push(p);
        }
    }
    let pair_of = |e: &Edge| {
        let p = (e.from.min(e.to), e.from.max(e.to));
        pairs.iter().position(|&q| q == p).unwrap_or(0)
    };
    if let Some(i) = reaches_all(n, &graph.edges, &leader_edges) {
        return Err(format!(
            "vehicle {i} receives nothing from the virtual leader, directly or through neighbours"
        ));
    }
    if args.switch_every.is_some() {
        if pairs.len() < 2 {
            return Err("--switch-every needs a graph with at least two edges".into());
        }
        for (k, p) in pairs.iter().enumerate() {
            let on: Vec<Edge> = graph.edges.iter().copied().filter(|e| pair_of(e) != k).collect();
            if let Some(i) = reaches_all(n, &on, &leader_edges) {
                return Err(format!(
                    "--switch-every: with edge {} -- {} down, vehicle {i} loses the virtual leader; use a \
                     2-edge-connected topology (ring, complete)",
                    p.0, p.1
                ));
            }
        }
    }
    for (i, my_slots) in slots.iter().enumerate().skip(1) {
        for (k, e) in my_slots.iter().enumerate() {
            let switches = args
                .switch_every
                .map(|every| switch_schedule(every, pair_of(e), pairs.len(), args.stop_time))
                .unwrap_or_default();
            let (src, dst) = (format!("ctrl{}", e.from), format!("ctrl{i}"));
            let status = format!("nbr_ok[{}]", k + 1);
            let l1 = link_xml(args.delay, args.period, args.loss, args.seed, Some(&status), &switches);
            connection(
                &mut s,
                &src,
                "varpi",
                &dst,
                &format!("nbr_varpi[{}]", k + 1),
                l1.as_deref(),
            );
            let l2 = link_xml(args.delay, args.period, args.loss, args.seed, None, &switches);
            connection(
                &mut s,
                &src,
                "varpi_dot",
                &dst,
                &format!("nbr_varpi_dot[{}]", k + 1),
                l2.as_deref(),
            );
        }
    }
    for e in &leader_edges {
        let dst = format!("ctrl{}", e.to);
        let l1 = link_xml(args.delay, args.period, 0.0, args.seed, Some("leader_ok"), &[]);
        connection(&mut s, "leader", "varpi", &dst, "leader_varpi", l1.as_deref());
        let l2 = link_xml(args.delay, args.period, 0.0, args.seed, None, &[]);
        connection(&mut s, "leader", "varpi_dot", &dst, "leader_varpi_dot", l2.as_deref());
    }
    s.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    let _ = writeln!(
        s,
        "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{}\"/>\n</ssd:SystemStructureDescription>",
        fmt_f(args.stop_time)
    );
    Ok(s)
}

/// `tern fleet`: writes the file, prints a one-line summary.
pub fn run(args: &FleetArgs) -> Result<String, String> {
    let ext = args.output.extension().and_then(|e| e.to_str()).unwrap_or("");
    if ext != "ssd" {
        return Err(format!(
            "{}: tern fleet writes an .ssd (pack it into an .ssp with `fmu-pack --scenarios DIR`)",
            args.output.display()
        ));
    }
    let text = build(args)?;
    std::fs::write(&args.output, &text).map_err(|e| format!("{}: {e}", args.output.display()))?;
    Ok(format!(
        "{}: {} vehicles, {} components, {} connections",
        args.output.display(),
        args.vehicles,
        2 * args.vehicles + 1,
        text.matches("<ssd:Connection ").count()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct P {
        #[command(flatten)]
        f: FleetArgs,
    }

    fn args(extra: &[&str]) -> FleetArgs {
        let mut v = vec!["x"];
        v.extend_from_slice(extra);
        P::parse_from(v).f
    }

    #[test]
    fn topologies_have_the_expected_edges() {
        let count = |name: &str, n: usize| topology(name, n).unwrap().edges.len();
        assert_eq!(count("ring", 5), 10);
        assert_eq!(count("line", 5), 8);
        assert_eq!(count("star", 5), 8);
        assert_eq!(count("complete", 5), 20);
        assert_eq!(count("ring", 1), 0);
        assert_eq!(count("ring", 2), 2);
    }

    #[test]
    fn edge_files_are_parsed_with_errors_naming_the_line() {
        let g = parse_edges("# fleet\n1 2\n2 > 3 0.5\n0 > 1\n", Path::new("g.txt"), 3).unwrap();
        assert_eq!(g.edges.len(), 3);
        assert_eq!(g.edges[2], Edge { from: 2, to: 3, w: 0.5 });
        assert_eq!(g.leader.unwrap(), vec![Edge { from: 0, to: 1, w: 1.0 }]);
        let e = parse_edges("1 2\n1 9\n", Path::new("g.txt"), 3).unwrap_err();
        assert!(e.contains("g.txt:2: '9' is not a vertex"), "{e}");
        let e = parse_edges("1 2 -1\n", Path::new("g.txt"), 3).unwrap_err();
        assert!(e.contains("g.txt:1: weight '-1'"), "{e}");
    }

    #[test]
    fn too_many_neighbours_is_an_error() {
        let e = build(&args(&["--vehicles", "10", "--topology", "complete"])).unwrap_err();
        assert!(e.contains("vehicle 1 has 9 neighbours"), "{e}");
        assert!(build(&args(&["--vehicles", "9", "--topology", "complete"])).is_ok());
    }

    #[test]
    fn switching_takes_one_edge_down_at_a_time_and_keeps_the_leader_reachable() {
        assert_eq!(
            switch_schedule(10.0, 0, 3, 45.0),
            vec![(10.0, false), (20.0, true), (40.0, false), (50.0, true)]
        );
        assert_eq!(switch_schedule(10.0, 2, 3, 45.0), vec![(30.0, false), (40.0, true)]);
        let e = build(&args(&["--vehicles", "4", "--topology", "line", "--switch-every", "5"])).unwrap_err();
        assert!(
            e.contains("with edge 1 -- 2 down, vehicle 2 loses the virtual leader"),
            "{e}"
        );
        let e = build(&args(&["--vehicles", "4", "--topology", "line", "--leader-to", "4"])).unwrap();
        assert!(e.contains("leader_varpi"));
    }

    #[test]
    fn the_ssd_reads_back_with_links() {
        let dir = std::env::temp_dir().join(format!("tern-fleet-test-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("fmu")).unwrap();
        for id in ["auv3", "consensus", "path"] {
            std::fs::write(dir.join("fmu").join(format!("{id}.fmu")), b"").unwrap();
        }
        let out = dir.join("fleet.ssd");
        let mut a = args(&[
            "--vehicles",
            "4",
            "--delay",
            "0.3",
            "--loss",
            "0.1",
            "--switch-every",
            "20",
        ]);
        a.output = out.clone();
        a.fmu_dir = dir.join("fmu");
        let text = build(&a).unwrap();
        assert!(text.contains("source=\"fmu/auv3.fmu\""));
        let s = crate::ssp::parse_ssd(&text, &out).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(s.components.len(), 9);
        // 8 plant-controller wires per vehicle, 2 per neighbour slot (ring: 2 each), 2 leader.
        assert_eq!(s.connections.len(), 4 * 8 + 4 * 2 * 2 + 2);
        let linked: Vec<_> = s
            .connections
            .iter()
            .filter(|c| c.annotations.iter().any(|a| a.ty == "org.tern.link"))
            .collect();
        assert_eq!(linked.len(), 4 * 2 * 2 + 2);
        for c in &linked {
            let spec = crate::ssp::link::parse_link(&c.annotations[0], "x").unwrap();
            assert_eq!(spec.delay, 0.3);
            if c.start_element.as_deref() != Some("leader") {
                assert_eq!(spec.loss, 0.1);
                // 4 pairs, windows of 20 s up to 100 s: each pair is down once or twice.
                assert!(matches!(spec.switches.len(), 2 | 4), "{:?}", spec.switches);
            }
        }
        let status: Vec<_> = linked
            .iter()
            .filter_map(|c| crate::ssp::link::parse_link(&c.annotations[0], "x").unwrap().status)
            .collect();
        assert_eq!(status.len(), 4 * 2 + 1);
        assert!(status.contains(&"leader_ok".to_owned()));
    }
}
