// The report page's logic: reads the inlined data (analysis/report/report_data.cpp), builds the
// Vega-Lite specs of every plot (rendered by vega-embed as SVG), the status, comparison and
// planner tables, the sortable and filterable episode table, and opens episode replays, loading
// each from its side file or its embedded element only when it is opened.
'use strict';

const data = JSON.parse(document.getElementById('report-data').textContent);
const el = (id) => document.getElementById(id);
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
const fmt = (v, d = 3) => (v === null || v === undefined ? '' : typeof v === 'number' ? Number(v.toFixed(d)).toString() : v);
// p-values as `compare` prints them (3 significant digits, 1.78e-15), not rounded to 0.
const fmtP = (v) => (v === null || v === undefined ? '' : Number(v.toPrecision(3)).toString());
const MAIN_METRICS = ['blocks_collected', 'sim_time_s', 'time_to_last_block_s', 'distance_m', 'collisions',
  'drift_final_m', 'ate_rmse_m', 'loc_ate_rmse_m', 'map_coverage', 'map_accuracy', 'path_ratio',
  'plan_failures', 'grasp_failures', 'detections_fp', 'waypoints_reached'];
const TABLE_METRICS = ['blocks_collected', 'sim_time_s', 'distance_m', 'collisions', 'drift_final_m',
  'ate_rmse_m', 'map_coverage', 'path_ratio', 'plans', 'plan_failures'];
const plots = [];  // {id, promise}

// One flat record per episode of every run.
const episodes = [];
for (const run of data.runs) {
  run.rows.forEach((row) => {
    const rec = { run: run.index, run_label: run.label, config: row.config, episode: row.episode,
      seed: row.seed, status: row.status, message: row.message };
    rec.config_label = run.parameters.length
      ? run.parameters.map((p, k) => p + '=' + row.params[k]).join(', ') : 'config ' + row.config;
    rec.params = Object.fromEntries(run.parameters.map((p, k) => [p, row.params[k]]));
    run.metrics.forEach((m, k) => { rec[m.name] = row.values[k]; });
    rec.group = (data.runs.length > 1 ? run.label + ' · ' : '') + rec.config_label;
    rec.key = run.index + ':' + row.config + ':' + row.episode;
    rec.has_replay = rec.key in data.replays;
    episodes.push(rec);
  });
}
const metricInfo = {};
for (const run of data.runs) for (const m of run.metrics) metricInfo[m.name] = m;

function embed(container, spec) {
  const div = document.createElement('div');
  div.className = 'plot';
  div.id = 'plot-' + plots.length;
  container.appendChild(div);
  spec.$schema = 'https://vega.github.io/schema/vega-lite/v6.json';
  const promise = vegaEmbed(div, spec, { renderer: 'svg', actions: false, tooltip: true }).then((result) => {
    result.view.addEventListener('click', (event, item) => {
      if (item && item.datum && item.datum.key) openEpisode(item.datum.key);
    });
    return result;
  });
  plots.push({ id: div.id, promise });
}

function replayCount(run) {
  const keys = Object.keys(data.replays).filter((k) => k.startsWith(run + ':'));
  const embedded = keys.filter((k) => data.replays[k].embedded).length;
  return keys.length + (embedded ? ` (${embedded} in the page)` : '');
}

function header() {
  el('runs').innerHTML = '<table><tr><th class="text">run</th><th class="text">file</th><th>episodes</th>' +
    '<th class="text">scenario digest</th><th>replays</th></tr>' + data.runs.map((r) =>
    `<tr><td class="text">${esc(r.label)}</td><td class="text">${esc(r.path)}</td><td>${r.rows.length}</td>` +
    `<td class="text">${esc(r.digest || 'no manifest')}</td>` +
    `<td>${replayCount(r.index)}</td></tr>`).join('') + '</table>';
  el('notes').innerHTML = data.notes.map((n) => `<p class="note">${esc(n)}</p>`).join('');
}

function statusTables() {
  const groups = [...new Set(episodes.map((e) => e.group))];
  let html = '<table><tr><th class="text">configuration</th><th>episodes</th><th>ok</th><th>timeout</th><th>error</th>' +
    '<th>blocks collected (mean)</th></tr>';
  for (const g of groups) {
    const rows = episodes.filter((e) => e.group === g);
    const count = (s) => rows.filter((e) => e.status === s).length;
    const blocks = rows.map((e) => e.blocks_collected).filter((v) => v !== null && v !== undefined);
    const mean = blocks.length ? blocks.reduce((a, b) => a + b, 0) / blocks.length : null;
    html += `<tr><td class="text">${esc(g)}</td><td>${rows.length}</td><td>${count('ok')}</td>` +
      `<td>${count('timeout')}</td><td>${count('error')}</td><td>${fmt(mean, 2)}</td></tr>`;
  }
  el('status-tables').innerHTML = html + '</table>';
}

function metricPlots() {
  const container = el('metric-plots');
  const tooltip = [{ field: 'group', title: 'configuration' }, { field: 'episode' }, { field: 'seed' },
    { field: 'status' }];
  if (metricInfo.blocks_collected) {
    embed(container, {
      title: 'Blocks collected: episodes per count', width: 360, height: 180,
      data: { values: episodes.filter((e) => e.blocks_collected !== null) },
      mark: { type: 'bar', tooltip: true },
      encoding: { x: { field: 'blocks_collected', type: 'ordinal', title: 'blocks collected' },
        y: { aggregate: 'count', title: 'episodes' }, xOffset: { field: 'group' },
        color: { field: 'group', title: 'configuration', legend: { orient: 'bottom', columns: 1 } } },
    });
  }
  for (const name of MAIN_METRICS) {
    const m = metricInfo[name];
    if (!m) continue;
    const values = episodes.filter((e) => e[name] !== null && e[name] !== undefined);
    if (!values.length) continue;
    const title = name + (m.unit ? ' (' + m.unit + ')' : '') + (m.better !== 'neither' ? ', ' + m.better + ' is better' : '');
    embed(container, {
      title, width: 360, height: { step: 34 }, data: { values },
      transform: [{ calculate: 'random()', as: 'jitter' }],
      encoding: { y: { field: 'group', type: 'nominal', title: null },
        x: { field: name, type: 'quantitative', title: name, scale: { zero: false }, axis: { format: '~r' } } },
      layer: [
        { mark: { type: 'boxplot', extent: 1.5, opacity: 0.35, outliers: false, size: 24 },
          encoding: { color: { field: 'group', legend: null } } },
        { mark: { type: 'point', filled: true, size: 28, cursor: 'pointer' },
          encoding: { yOffset: { field: 'jitter', type: 'quantitative', scale: { domain: [0, 1], range: [7, 27] } },
            color: { field: 'status', scale: { domain: ['ok', 'timeout', 'error'], range: ['#1f77b4', '#ff7f0e', '#d62728'] } },
            tooltip: [...tooltip, { field: name, format: '.4~g' }] } },
      ],
    });
  }
}

function comparison() {
  const body = el('compare-body');
  if (!data.comparisons.length) { body.innerHTML = '<p>One run: nothing to compare. Give two or more CSVs.</p>'; return; }
  for (const c of data.comparisons) {
    const h = document.createElement('div');
    let html = `<h3>${esc(c.candidate)} vs ${esc(c.base)}</h3>` + c.notes.map((n) => `<p class="note">note: ${esc(n)}</p>`).join('');
    for (const g of c.configs) {
      const label = Object.entries(g.config).map(([k, v]) => k + '=' + v).join(', ') || 'all rows';
      html += `<h4>${esc(label)}: ${g.base_rows} base rows, ${g.candidate_rows} candidate rows, ${g.paired_rows} paired by seed</h4>` +
        '<table><tr><th class="text">metric</th><th class="text">test</th><th>n</th><th>base</th><th>candidate</th>' +
        '<th>diff [95% CI]</th><th>change</th><th>p</th><th class="text">verdict</th></tr>';
      for (const m of g.metrics) {
        if (m.verdict === 'not comparable' && m.n_base === 0 && m.n_candidate === 0) continue;
        const cls = m.verdict === 'better' ? 'verdict-better' : m.verdict === 'worse' ? 'verdict-worse' : '';
        html += `<tr><td class="text">${esc(m.metric)}</td><td class="text">${esc(m.test)}</td>` +
          `<td>${m.paired ? m.n_base : m.n_base + '+' + m.n_candidate}</td><td>${fmt(m.base_mean, 4)}</td>` +
          `<td>${fmt(m.candidate_mean, 4)}</td><td>${fmt(m.diff, 4)} [${fmt(m.diff_ci[0], 4)}, ${fmt(m.diff_ci[1], 4)}]</td>` +
          `<td>${m.rel_change === null ? '' : (100 * m.rel_change).toFixed(1) + '%'}</td><td>${fmtP(m.p_value)}</td>` +
          `<td class="text ${cls}">${esc(m.verdict)}${m.note ? ' (' + esc(m.note) + ')' : ''}</td></tr>`;
      }
      html += '</table>';
    }
    h.innerHTML = html;
    body.appendChild(h);
    if (c.rliable && c.rliable.pairs > 0) rliable(body, c);
  }
}

// rliable's summaries: IQM with its CI, the performance profile with CI bands, and the paired
// probability of improvement.
function rliable(body, c) {
  const r = c.rliable, base = data.runs[0].label, cand = c.candidate.replace(/^.*\//, '').replace(/\.csv$/, '');
  const p = document.createElement('p');
  p.innerHTML = `<b>${esc(r.metric)}</b>, rliable summaries over ${r.pairs} seed pairs in ${r.strata} configuration${r.strata === 1 ? '' : 's'} ` +
    `(95% seed-paired stratified bootstrap): IQM ${fmt(r.iqm.base)} → ${fmt(r.iqm.candidate)} ` +
    `(diff ${fmt(r.iqm.diff)} [${fmt(r.iqm.diff_ci[0])}, ${fmt(r.iqm.diff_ci[1])}]); ` +
    `P(candidate > base) + ½P(equal) = ${fmt(r.p_improvement.value)} [${fmt(r.p_improvement.ci[0])}, ${fmt(r.p_improvement.ci[1])}]`;
  body.appendChild(p);
  const grid = document.createElement('div');
  grid.className = 'grid';
  body.appendChild(grid);
  embed(grid, {
    title: 'IQM of ' + r.metric + ' (95% CI)', width: 260, height: { step: 40 },
    data: { values: [{ run: base, iqm: r.iqm.base, lo: r.iqm.base_ci[0], hi: r.iqm.base_ci[1] },
      { run: cand, iqm: r.iqm.candidate, lo: r.iqm.candidate_ci[0], hi: r.iqm.candidate_ci[1] }] },
    encoding: { y: { field: 'run', type: 'nominal', title: null, sort: null } },
    layer: [{ mark: { type: 'rule', strokeWidth: 3 }, encoding: { x: { field: 'lo', type: 'quantitative', title: 'IQM' }, x2: { field: 'hi' }, color: { field: 'run', legend: null } } },
      { mark: { type: 'point', filled: true, size: 90, color: 'black' }, encoding: { x: { field: 'iqm', type: 'quantitative' }, tooltip: [{ field: 'iqm', format: '.3f' }, { field: 'lo', format: '.3f' }, { field: 'hi', format: '.3f' }] } }],
  });
  const profile = [];
  r.profile.thresholds.forEach((k, i) => {
    profile.push({ run: base, k, frac: r.profile.base[i], lo: r.profile.base_ci[i][0], hi: r.profile.base_ci[i][1] });
    profile.push({ run: cand, k, frac: r.profile.candidate[i], lo: r.profile.candidate_ci[i][0], hi: r.profile.candidate_ci[i][1] });
  });
  embed(grid, {
    title: 'Performance profile: fraction of episodes with ≥ k ' + r.metric, width: 320, height: 200,
    data: { values: profile },
    encoding: { x: { field: 'k', type: 'quantitative', title: 'k', axis: { tickMinStep: 1 } }, color: { field: 'run', title: null, sort: null } },
    layer: [{ mark: { type: 'area', opacity: 0.2, interpolate: 'step-after' }, encoding: { y: { field: 'lo', type: 'quantitative', title: 'fraction ≥ k', scale: { domain: [0, 1] } }, y2: { field: 'hi' } } },
      { mark: { type: 'line', interpolate: 'step-after', point: true }, encoding: { y: { field: 'frac', type: 'quantitative' }, tooltip: [{ field: 'run' }, { field: 'k' }, { field: 'frac', format: '.2f' }, { field: 'lo', format: '.2f' }, { field: 'hi', format: '.2f' }] } }],
  });
  embed(grid, {
    title: 'P(' + cand + ' > ' + base + ') + ½P(equal), paired by seed', width: 260, height: 60,
    data: { values: [{ what: 'P(improvement)', p: r.p_improvement.value, lo: r.p_improvement.ci[0], hi: r.p_improvement.ci[1] }] },
    layer: [{ mark: { type: 'rule', strokeWidth: 3, color: '#4c78a8' }, encoding: { y: { field: 'what', type: 'nominal', title: null }, x: { field: 'lo', type: 'quantitative', scale: { domain: [0, 1] }, title: 'probability' }, x2: { field: 'hi' } } },
      { mark: { type: 'point', filled: true, size: 90, color: 'black' }, encoding: { y: { field: 'what', type: 'nominal' }, x: { field: 'p', type: 'quantitative' }, tooltip: [{ field: 'p', format: '.3f' }, { field: 'lo', format: '.3f' }, { field: 'hi', format: '.3f' }] } },
      // The even chance: a vertical line across the plot.
      { data: { values: [{ half: 0.5 }] }, mark: { type: 'rule', strokeDash: [4, 4], color: 'grey' }, encoding: { x: { field: 'half', type: 'quantitative' } } }],
  });
}

// Planner × smoother: per pair of values (swept, or the single values of a run), the mean path
// ratio, plan failures per plan and the mean planner iterations.
function plannerTable() {
  const body = el('planner-body');
  const planned = episodes.filter((e) => e.plans !== null && e.plans !== undefined && e.plans > 0);
  if (!planned.length) { body.innerHTML = '<p>No episode planned a path (no planning columns measured).</p>'; return; }
  const planner = (e) => e.params['planner.name'] || '(scenario planner)';
  const smoother = (e) => e.params['planner.smoother'] || '(scenario smoother)';
  const rows = [...new Set(planned.map(planner))], cols = [...new Set(planned.map(smoother))];
  const mean = (xs) => (xs.length ? xs.reduce((a, b) => a + b, 0) / xs.length : null);
  let html = '<table><tr><th class="text">planner \\ smoother</th>' + cols.map((c) => `<th>${esc(c)}</th>`).join('') + '</tr>';
  for (const r of rows) {
    html += `<tr><td class="text">${esc(r)}</td>`;
    for (const c of cols) {
      const es = planned.filter((e) => planner(e) === r && smoother(e) === c);
      if (!es.length) { html += '<td></td>'; continue; }
      const ratio = mean(es.map((e) => e.path_ratio).filter((v) => v !== null));
      const fails = es.reduce((a, e) => a + (e.plan_failures || 0), 0), plans = es.reduce((a, e) => a + e.plans, 0);
      const iters = mean(es.map((e) => e.planner_iterations).filter((v) => v !== null && v !== undefined));
      html += `<td>path ratio ${fmt(ratio)}<br>failures ${fails}/${plans}<br>iterations ${fmt(iters, 0)}</td>`;
    }
    html += '</tr>';
  }
  body.innerHTML = html + '</table><p>Path ratio: planned (smoothed) length over the exact shortest length, mean over episodes.</p>';
}

const table = { sort: null, ascending: true };
function episodeTable() {
  const columns = ['run_label', 'config_label', 'episode', 'seed', 'status',
    ...TABLE_METRICS.filter((m) => metricInfo[m]), 'message'];
  if (data.runs.length < 2) columns.shift();
  const text = el('episode-filter').value.toLowerCase(), status = el('status-filter').value;
  const onlyReplays = el('replay-filter').checked;
  let rows = episodes.filter((e) => (!status || e.status === status) && (!onlyReplays || e.has_replay) &&
    (!text || columns.some((c) => String(e[c] ?? '').toLowerCase().includes(text))));
  if (table.sort) {
    const k = table.sort, dir = table.ascending ? 1 : -1;
    rows = rows.slice().sort((a, b) => {
      const x = a[k], y = b[k];
      if (x === y) return 0;
      if (x === null || x === undefined) return 1;
      if (y === null || y === undefined) return -1;
      const nx = Number(x), ny = Number(y);
      return (isNaN(nx) || isNaN(ny) ? String(x).localeCompare(String(y)) : nx - ny) * dir;
    });
  }
  const numeric = (c) => TABLE_METRICS.includes(c) || c === 'episode';
  let html = '<tr><th></th>' + columns.map((c) => `<th data-col="${c}" class="${numeric(c) ? '' : 'text'}">${esc(c.replace('_label', ''))}` +
    (table.sort === c ? (table.ascending ? ' ▲' : ' ▼') : '') + '</th>').join('') + '</tr>';
  for (const e of rows)
    html += `<tr class="clickable${e.has_replay ? ' has-replay' : ''}" data-key="${e.key}"><td>${e.has_replay ? '▶' : ''}</td>` +
      columns.map((c) => `<td class="${numeric(c) ? '' : 'text'}">${esc(fmt(e[c], 4))}</td>`).join('') + '</tr>';
  el('episode-table').innerHTML = html;
  el('episode-count').textContent = rows.length + ' of ' + episodes.length + ' episodes';
}

// A side file is a script that calls aislebenchReplay(key, replay): a <script src> loads from a
// file:// page, where fetch() of a sibling file is refused. Embedded replays are JSON elements,
// parsed on demand so that opening the page does not parse them all.
const replayWaiting = new Map();  // key -> resolve, while its side file loads
window.aislebenchReplay = (key, replay) => { const done = replayWaiting.get(key); if (done) done(replay); };
function loadReplay(key) {
  const where = data.replays[key];
  if (where.embedded) return new Promise((resolve) => resolve(JSON.parse(el('replay-' + key).textContent)));
  return new Promise((resolve, reject) => {
    const script = document.createElement('script');
    replayWaiting.set(key, resolve);
    const finish = () => { replayWaiting.delete(key); script.remove(); };
    script.onload = finish;
    script.onerror = () => {
      finish();
      reject(new Error(`the replay's file ${where.file} is not beside this page: keep the report's folder whole`));
    };
    script.src = where.file;
    document.body.appendChild(script);
  });
}

let player = null, opening = null;
function openEpisode(key) {
  opening = key;
  const e = episodes.find((x) => x.key === key);
  for (const tr of document.querySelectorAll('#episode-table tr.selected')) tr.classList.remove('selected');
  const tr = document.querySelector(`#episode-table tr[data-key="${key}"]`);
  if (tr) tr.classList.add('selected');
  const title = e ? `${e.group}, episode ${e.episode} (seed ${e.seed}, ${e.status})` : key;
  if (!(key in data.replays)) {
    el('replay-title').textContent = title + ': not replayed; run report again with --replay ' +
      (e ? e.config + ':' + e.episode : key);
    return;
  }
  el('replay-title').textContent = title + ': loading its replay';
  el('replay').scrollIntoView();
  // For tests and scripts: resolves when the replay opened last is playing.
  window.replayOpened = loadReplay(key).then((replay) => {
    if (opening !== key) return;  // another episode was opened meanwhile
    player.load(replay, title);
    player.play();
  }, (error) => { if (opening === key) el('replay-title').textContent = title + ': ' + error.message; });
}

header();
statusTables();
metricPlots();
comparison();
plannerTable();
episodeTable();
player = new ReplayPlayer(el('replay-canvas'), { play: el('replay-play'), speed: el('replay-speed'),
  scrub: el('replay-scrub'), time: el('replay-time'), state: el('replay-state'), events: el('replay-events'),
  title: el('replay-title') });
el('episode-table').addEventListener('click', (ev) => {
  const th = ev.target.closest('th[data-col]');
  if (th) {
    table.ascending = table.sort === th.dataset.col ? !table.ascending : true;
    table.sort = th.dataset.col;
    episodeTable();
    return;
  }
  const tr = ev.target.closest('tr[data-key]');
  if (tr) openEpisode(tr.dataset.key);
});
for (const id of ['episode-filter', 'status-filter', 'replay-filter']) el(id).addEventListener('input', episodeTable);
// For tests and scripts: resolves when every plot has rendered.
window.reportReady = Promise.all(plots.map((p) => p.promise)).then(() => plots.length);
