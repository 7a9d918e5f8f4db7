//! Tactics and the anytime search of a worker (`Search`): parsing and checking tactics,
//! merging reports and trees, the page's tree memory ceiling.

use super::*;

/// The canonical name of a tactic (`"smcts-m:policy=rm,iterations=500"` and the like),
/// or an error naming what is wrong with it: lets a page validate a tactic before use.
#[wasm_bindgen(js_name = checkTactic)]
pub fn check_tactic(
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
) -> Result<String, JsValue> {
    Ok(tactic_of(tactic)?.name())
}

/// A tactic in its canonical parsed form: `{ name, kind, search, options }` where
/// `options` holds every SMCTS option's value by its object key (`timeMs`), `null`
/// where not set; or the error naming what is wrong with it. Pages read this rather
/// than parse tactic strings themselves.
#[wasm_bindgen(js_name = parseTactic, unchecked_return_type = "ParsedTactic")]
pub fn parse_tactic(
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
) -> Result<JsValue, JsValue> {
    to_js(&crate::boundary::describe::parse_tactic(&tactic_of(
        tactic,
    )?))
}

/// The SMCTS configuration of a search tactic (an error for other tactics).
pub(super) fn search_config_of(tactic: JsValue) -> Result<SearchConfig, JsValue> {
    match tactic_of(tactic)? {
        Tactic::Smcts(config) => Ok(config),
        _ => Err(fail(
            "tactic",
            "needs an SMCTS tactic (smcts, smcts-g, smcts-m, smcts-eg)",
        )),
    }
}

/// Merges the reports of searches of the same position (root-parallel search, e.g.
/// one per worker): statistics add and the views (marginals, matrix, Nash strategy)
/// are recomputed under `tactic`'s final-move rule.
#[wasm_bindgen(js_name = mergeReports, unchecked_return_type = "SearchReport")]
pub fn merge_reports(
    #[wasm_bindgen(unchecked_param_type = "SearchReport[]")] reports: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
) -> Result<JsValue, JsValue> {
    let config = search_config_of(tactic)?;
    let reports: Vec<crate::engine::search::SearchReport> = from_js("reports", reports)?;
    for (k, r) in reports.iter().enumerate() {
        r.validate()
            .map_err(|e| js_err(e.within(&format!("reports[{k}]"))))?;
    }
    let mut it = reports.into_iter();
    let mut merged = it
        .next()
        .ok_or_else(|| fail("reports", "needs at least one report"))?;
    for (k, r) in it.enumerate() {
        merged
            .merge(&r, &config)
            .map_err(|e| js_err(e.within(&format!("reports[{}]", k + 1))))?;
    }
    to_js(&merged)
}

/// Merges the packed tree snapshots (`Search.treeSnapshotPacked`, one `Float64Array`
/// each) of searches of the same position (root-parallel workers) into one
/// `TreeSnapshot`: nodes are matched by their joint-action path from the root, visits
/// and value sums add, and the merged tree is cut to `limits` (as `treeSnapshot`'s,
/// default 2,000 nodes) keeping the most visited nodes; what it leaves out is counted
/// in the parents' `hiddenChildren` and `hiddenVisits`. One snapshot comes back as it
/// was. At most 64 snapshots, each checked.
#[wasm_bindgen(js_name = mergeTreeSnapshots, unchecked_return_type = "TreeSnapshot")]
pub fn merge_tree_snapshots(
    #[wasm_bindgen(unchecked_param_type = "Float64Array[]")] snapshots: JsValue,
    limits: Option<TreeLimitsArg>,
) -> Result<JsValue, JsValue> {
    use crate::engine::search::{MAX_SNAPSHOT_NODES, PACKED_HEADER, PACKED_NODE, TreeSnapshot};
    let limits: Option<crate::engine::search::TreeLimits> = from_js("limits", given(limits))?;
    let limits = limits.unwrap_or_default();
    limits.validate().map_err(|e| js_err(e.within("limits")))?;
    let list = js_sys::Array::from(&bounded_list("snapshots", snapshots)?);
    let most = PACKED_HEADER + PACKED_NODE * MAX_SNAPSHOT_NODES as usize;
    let mut snaps = Vec::with_capacity(list.length() as usize);
    for (k, v) in list.iter().enumerate() {
        let field = format!("snapshots[{k}]");
        let a = v.dyn_ref::<js_sys::Float64Array>().ok_or_else(|| {
            fail(
                &field,
                &format!(
                    "must be a Float64Array from treeSnapshotPacked (got {})",
                    type_name(&v)
                ),
            )
        })?;
        if a.length() as usize > most {
            return Err(fail_value(
                &field,
                format!("{} numbers", a.length()),
                &format!("at most {most}"),
            ));
        }
        let snap = TreeSnapshot::unpack(&a.to_vec()).map_err(|e| js_err(e.within(&field)))?;
        snaps.push(snap);
    }
    to_js_via_json(&crate::engine::search::merge_snapshots(&snaps, &limits).map_err(js_err)?)
}

/// Merges the details (`Search.nodeDetail`) of the node of one path opened in searches
/// of the same position (root-parallel workers): statistics add and the selection
/// policy's terms (`tactic`'s), the value matrix and its Nash solution are derived from
/// the sums. At most 64 details, all of the same path.
#[wasm_bindgen(js_name = mergeNodeDetails, unchecked_return_type = "NodeDetail")]
pub fn merge_node_details(
    #[wasm_bindgen(unchecked_param_type = "NodeDetail[]")] details: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
) -> Result<JsValue, JsValue> {
    let config = search_config_of(tactic)?;
    let details: Vec<crate::engine::search::NodeDetail> =
        from_js("details", bounded_list("details", details)?)?;
    to_js(&crate::engine::search::merge_node_details(&details, &config.policy).map_err(js_err)?)
}

/// A JS array of at most [`crate::engine::search::MAX_MERGED_SNAPSHOTS`] items, refused by its
/// length before any item is read.
pub(super) fn bounded_list(field: &str, v: JsValue) -> Result<JsValue, JsValue> {
    let most = crate::engine::search::MAX_MERGED_SNAPSHOTS;
    if !js_sys::Array::is_array(&v) {
        return Err(fail(
            field,
            &format!("must be an array (got {})", type_name(&v)),
        ));
    }
    let n = js_sys::Array::from(&v).length() as usize;
    if n == 0 || n > most {
        return Err(fail_value(
            field,
            format!("{n} items"),
            &format!("must hold 1 to {most}"),
        ));
    }
    Ok(v)
}

/// The final move of `player` (1 or 2) from a (merged) search report under `tactic`'s
/// final-move rule, ties and mixed strategies drawn from `seed`.
#[wasm_bindgen(js_name = chooseMove, unchecked_return_type = "Maneuver")]
pub fn choose_move(
    #[wasm_bindgen(unchecked_param_type = "SearchReport")] report: JsValue,
    #[wasm_bindgen(unchecked_param_type = "1 | 2")] player: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
) -> Result<String, JsValue> {
    let p = player_of(&player)?;
    let config = search_config_of(tactic)?;
    let report = report_of("report", report)?;
    let mut rng = Rng::stream(seed_arg(&seed)?, streams::FINAL_MOVE);
    Ok(final_move(&report.stats, p, &config, &mut rng))
}

/// The maneuver `player` plays from root statistics under `config`'s final-move rule.
pub(super) fn final_move(
    stats: &crate::engine::search::RootStats,
    player: Player,
    config: &SearchConfig,
    rng: &mut Rng,
) -> String {
    let a = crate::engine::search::choose(stats, player, config, rng);
    Maneuver::from_index(a)
        .unwrap_or(Maneuver::Hold)
        .name()
        .to_string()
}

/// A search report from JS, decoded and checked (its shapes and counts) like any input.
pub(super) fn report_of(
    field: &str,
    v: JsValue,
) -> Result<crate::engine::search::SearchReport, JsValue> {
    let r: crate::engine::search::SearchReport = from_js(field, v)?;
    r.validate().map_err(|e| js_err(e.within(field)))?;
    Ok(r)
}

/// A tactic from a JS name or `{ kind, ...options }` object.
pub(super) fn tactic_of(v: JsValue) -> Result<Tactic, JsValue> {
    decode::tactic(&json_of("tactic", &v)?).map_err(js_err)
}

/// An SMCTS search from an engagement's current state, run in chunks (anytime use in
/// a worker: `run(n)`, post progress, check for a stop request, repeat).
#[wasm_bindgen]
pub struct Search {
    inner: crate::engine::search::Search<Dogfight>,
    player: Player,
    rng: Rng,
}

#[wasm_bindgen]
impl Search {
    /// A search for `player` (1 or 2) from `engagement`'s current state with an SMCTS
    /// `tactic` (name or `{ kind, ...options }`, as in `Engagement.decide`), seeded by
    /// `seed` (different seeds in different workers, then `merge` the reports).
    /// Refused (path `engagement`) once the engagement is over, whatever ended it.
    #[wasm_bindgen(constructor)]
    pub fn new(
        engagement: &Engagement,
        #[wasm_bindgen(unchecked_param_type = "1 | 2")] player: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TacticSpec")] tactic: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<Search, JsValue> {
        let player = player_of(&player)?;
        let Tactic::Smcts(config) = tactic_of(tactic)? else {
            return Err(fail(
                "tactic",
                "a Search needs an SMCTS tactic (smcts, smcts-g, smcts-m)",
            ));
        };
        let seed = seed_arg(&seed)?;
        let root = *engagement.m.search_root().map_err(js_err)?;
        let inner = crate::engine::search::Search::new(
            engagement.m.game().clone(),
            root,
            within_page(config),
            seed,
        )
        .map_err(js_err)?;
        Ok(Search {
            inner,
            player,
            rng: Rng::stream(seed, streams::FINAL_MOVE),
        })
    }

    /// Runs at most `iterations` more iterations within the budget (time budgets read
    /// `Date.now()`); returns `{ iterations, nodes, elapsedMs, done }`.
    #[wasm_bindgen(unchecked_return_type = "Progress")]
    pub fn run(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] iterations: JsValue,
    ) -> Result<JsValue, JsValue> {
        let n = integer_of("iterations", &iterations, 0, MAX_SAFE_INTEGER)?;
        to_js(&self.inner.run(n, &JsClock))
    }

    /// The final move now (`"left" | "hold" | "right"`), under the tactic's final-move
    /// rule, ties broken at random.
    #[wasm_bindgen(unchecked_return_type = "Maneuver")]
    pub fn best(&mut self) -> String {
        let stats = self.inner.root_stats();
        final_move(&stats, self.player, self.inner.config(), &mut self.rng)
    }

    /// Moves the root to the child of the joint maneuver actually flown (tree reuse,
    /// exact statistics of that child kept); `false` when that child was never
    /// expanded, in which case the search starts afresh from the new position.
    pub fn advance(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Maneuver")] a1: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Maneuver")] a2: JsValue,
    ) -> Result<bool, JsValue> {
        let [m1, m2] = joint_of(&a1, &a2)?;
        Ok(self.inner.advance(m1.index(), m2.index()))
    }

    /// Replaces the search's random stream (one fresh seed per decision of a reused
    /// tree).
    pub fn reseed(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: JsValue,
    ) -> Result<(), JsValue> {
        let seed = seed_arg(&seed)?;
        self.inner.reseed(seed);
        self.rng = Rng::stream(seed, streams::FINAL_MOVE);
        Ok(())
    }

    /// The search report (marginals, root value matrix, Nash strategy, principal line).
    #[wasm_bindgen(unchecked_return_type = "SearchReport")]
    pub fn report(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.report())
    }

    /// A bounded snapshot of the top of the tree, breadth-first: `{ nodes: [{ parent,
    /// a1, a2, depth, visits, ended, value, terminal, children, hiddenChildren,
    /// hiddenVisits }], iterations, treeNodes, maxDepth, rootVisits, limits }`.
    /// `limits` (all optional): `{ maxNodes (default 2,000, at most 20,000),
    /// minVisits, maxDepth }`; what they leave out is counted in the parent's
    /// `hiddenChildren` and `hiddenVisits`. Its cost is bounded by `maxNodes`, so a
    /// worker can post one with every progress message of its `run` loop.
    #[wasm_bindgen(js_name = treeSnapshot, unchecked_return_type = "TreeSnapshot")]
    pub fn tree_snapshot(&self, limits: Option<TreeLimitsArg>) -> Result<JsValue, JsValue> {
        to_js_via_json(&self.snapshot(limits)?)
    }

    /// The same snapshot as `treeSnapshot`, packed into one `Float64Array` (a header of
    /// 8 numbers, then 11 per node): what a worker posts, for `mergeTreeSnapshots` to
    /// merge and unpack on the page at the cost of a copy.
    #[wasm_bindgen(js_name = treeSnapshotPacked)]
    pub fn tree_snapshot_packed(
        &self,
        limits: Option<TreeLimitsArg>,
    ) -> Result<js_sys::Float64Array, JsValue> {
        Ok(js_sys::Float64Array::from(
            &self.snapshot(limits)?.pack()[..],
        ))
    }

    /// The tree snapshot under `limits` (the default ones when left out).
    fn snapshot(
        &self,
        limits: Option<TreeLimitsArg>,
    ) -> Result<crate::engine::search::TreeSnapshot, JsValue> {
        let limits: Option<crate::engine::search::TreeLimits> = from_js("limits", given(limits))?;
        self.inner
            .tree_snapshot(&limits.unwrap_or_default())
            .map_err(|e| js_err(e.within("limits")))
    }

    /// The node reached by the joint maneuvers of `path` (`[a1, a2]` indices, 0 = left,
    /// 1 = hold, 2 = right; `[]` is the root), opened: `{ path, depth, visits, ended,
    /// value, terminal, policy, players, matrix, jointVisits, nash, stats }` where
    /// `players[p]` is player p + 1's marginal table (per maneuver `visits`, `mean`,
    /// the policy's `score` and its terms: UCB's `exploration` (and UCB1-Tuned's
    /// `variance`), Thompson's `alpha` and `beta`, EXP3's `weight` and `probability`,
    /// regret matching's `regret`, `probability` and `average`), `matrix` player 1's
    /// mean value of each joint child and `nash` its Nash solution. `preview(path)` of
    /// the searched engagement flies the node's line. A path that leads to no expanded
    /// node is refused at its first bad step (`path[k]`).
    #[wasm_bindgen(js_name = nodeDetail, unchecked_return_type = "NodeDetail")]
    pub fn node_detail(
        &self,
        #[wasm_bindgen(unchecked_param_type = "[number, number][]")] path: JsValue,
    ) -> Result<JsValue, JsValue> {
        let path: Vec<[usize; 2]> = from_js("path", path)?;
        to_js(&self.inner.node_detail(&path).map_err(js_err)?)
    }

    /// Runs exactly one more iteration, the search's own, and returns what it did
    /// phase by phase (the paper's Algorithm 1): `{ iteration, selection, expansion,
    /// unexpanded, playout, backup, line }`. `selection` is the path down the tree
    /// (per level both players' chosen maneuvers, the scores they chose among and
    /// their probabilities), `expansion` the node added (none at a terminal state or
    /// at the node budget or memory ceiling, then `unexpanded` is the joint maneuver
    /// played out from), `playout` the `K_sim` states flown (`actions`, shaped
    /// `rewards`, the `discounted` sums and the normalised `value` backed up),
    /// `backup` both players' marginal of the chosen maneuver before and after at each
    /// node from the deepest up. `line` is the selection's joint maneuvers then the
    /// playout's: `Engagement.preview(line)` flies it as a ghost track. The budget does
    /// not stop it; a terminal root is refused.
    #[wasm_bindgen(js_name = iterateTraced, unchecked_return_type = "IterationTrace")]
    pub fn iterate_traced(&mut self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.iterate_traced().map_err(js_err)?)
    }

    /// This search's report merged with `other` (a report of a search of the same
    /// position, e.g. from another worker): statistics add, views are recomputed.
    #[wasm_bindgen(unchecked_return_type = "SearchReport")]
    pub fn merge(
        &self,
        #[wasm_bindgen(unchecked_param_type = "SearchReport")] other: JsValue,
    ) -> Result<JsValue, JsValue> {
        let other = report_of("other", other)?;
        let mut mine = self.inner.report();
        mine.merge(&other, self.inner.config()).map_err(js_err)?;
        to_js(&mine)
    }
}

thread_local! {
    /// The memory ceiling of every search tree this instance builds, MiB, once a pool
    /// gave its worker a share of the page's (`setTreeMemoryCeiling`).
    pub(super) static TREE_CEILING_MB: core::cell::Cell<Option<u32>> = const { core::cell::Cell::new(None) };
}

/// A search configuration within this instance's tree ceiling.
pub(super) fn within_page(config: SearchConfig) -> SearchConfig {
    crate::boundary::page::within_ceiling(config, TREE_CEILING_MB.with(core::cell::Cell::get))
}

/// A tactic within this instance's tree ceiling (only search tactics have a tree).
pub(super) fn within_tree_ceiling(t: Tactic) -> Tactic {
    match t {
        Tactic::Smcts(config) => Tactic::Smcts(within_page(config)),
        other => other,
    }
}

/// The bounds of a page's pool of `workers` workers (clamped to `[1, maxWorkers]`):
/// `{ workers, maxWorkers, pageMemoryMb, treeMemoryMb, keepMemoryMb }`. Every worker
/// gives its instance `treeMemoryMb` (`setTreeMemoryCeiling`), so that the page's
/// search trees hold at most `pageMemoryMb` together however many workers it runs; a
/// worker that keeps more than `keepMemoryMb` beyond a fresh instance's memory once
/// its work is given back is replaced (wasm memory never shrinks).
#[wasm_bindgen(js_name = poolLimits, unchecked_return_type = "PoolLimits")]
pub fn pool_limits(
    #[wasm_bindgen(unchecked_param_type = "number")] workers: JsValue,
) -> Result<JsValue, JsValue> {
    let n = integer_of("workers", &workers, 1, MAX_SAFE_INTEGER)?;
    to_js(&crate::boundary::page::pool_limits(
        u32::try_from(n).unwrap_or(u32::MAX),
    ))
}

/// Caps the memory of every search tree this instance builds from now on at `mb` MiB
/// (a tactic's own `memory-mb` applies when it is lower): a worker's share of its
/// page's memory (`poolLimits(n).treeMemoryMb`).
#[wasm_bindgen(js_name = setTreeMemoryCeiling)]
pub fn set_tree_memory_ceiling(
    #[wasm_bindgen(unchecked_param_type = "number")] mb: JsValue,
) -> Result<(), JsValue> {
    let r = SearchConfig::MEMORY_MB;
    let mb = integer_of("mb", &mb, r.min as u64, r.max as u64)?;
    TREE_CEILING_MB.with(|c| c.set(Some(mb as u32)));
    Ok(())
}
