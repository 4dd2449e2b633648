// Opens an aislebench report (index.html) in headless Chromium, driven over the DevTools
// protocol on a pipe (no extra package), and fails on any console error, uncaught exception or
// failed request; checks that every plot rendered a non-empty SVG, that clicking an episode
// opens its replay (loaded from its side file when not embedded) and that the replay's clock
// advances; saves screenshots and writes the page's timings to OUT_DIR/timing.json: load event,
// first contentful paint and every plot rendered (from navigation start), and click to replay.
// Usage: node report-browser-check.mjs REPORT.html OUT_DIR [CHROMIUM]
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

const [page, outDir, chromium = '/usr/bin/chromium'] = process.argv.slice(2);
if (!page || !outDir) {
  console.error('usage: node report-browser-check.mjs REPORT.html OUT_DIR [CHROMIUM]');
  process.exit(2);
}
mkdirSync(outDir, { recursive: true });
const profile = mkdtempSync(join(tmpdir(), 'ab-chromium-'));
const browser = spawn(chromium, [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--disable-extensions', '--hide-scrollbars', `--user-data-dir=${profile}`,
  '--remote-debugging-pipe', 'about:blank',
], { stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
let stderr = '';
browser.stderr.on('data', (d) => { stderr += d; });

// The protocol: JSON messages separated by NUL, commands on fd 3, replies and events on fd 4.
let nextId = 1, buffer = '';
const pending = new Map(), listeners = [];
browser.stdio[4].on('data', (chunk) => {
  buffer += chunk.toString();
  let end;
  while ((end = buffer.indexOf('\0')) >= 0) {
    const msg = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    if (msg.id && pending.has(msg.id)) {
      const { resolve: ok, reject } = pending.get(msg.id);
      pending.delete(msg.id);
      if (msg.error) reject(new Error(JSON.stringify(msg.error))); else ok(msg.result);
    } else if (msg.method) for (const l of listeners) l(msg);
  }
});
function send(method, params = {}, sessionId) {
  const id = nextId++;
  browser.stdio[3].write(JSON.stringify({ id, method, params, sessionId }) + '\0');
  return new Promise((ok, reject) => pending.set(id, { resolve: ok, reject }));
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const failures = [];
let passed = 0;
function check(ok, what) {
  if (ok) { passed += 1; console.log('ok   ' + what); } else { failures.push(what); console.log('FAIL ' + what); }
}

async function main() {
  const timeout = setTimeout(() => { console.error('report-browser-check: timed out\n' + stderr); process.exit(1); }, 120000);
  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  const s = (method, params) => send(method, params, sessionId);
  const problems = [];
  let loaded = null, replayMs = null;
  listeners.push((m) => {
    if (m.sessionId !== sessionId) return;
    if (m.method === 'Runtime.consoleAPICalled' && (m.params.type === 'error' || m.params.type === 'assert'))
      problems.push('console error: ' + m.params.args.map((a) => a.value ?? a.description).join(' '));
    if (m.method === 'Runtime.exceptionThrown')
      problems.push('exception: ' + (m.params.exceptionDetails.exception?.description || m.params.exceptionDetails.text));
    if (m.method === 'Log.entryAdded' && m.params.entry.level === 'error')
      problems.push('log error: ' + m.params.entry.text + ' ' + (m.params.entry.url || ''));
    if (m.method === 'Network.loadingFailed') problems.push('failed request: ' + m.params.errorText);
    if (m.method === 'Network.requestWillBeSent' && !m.params.request.url.startsWith('file:') &&
        !m.params.request.url.startsWith('data:') && !m.params.request.url.startsWith('blob:'))
      problems.push('network request: ' + m.params.request.url);
    if (m.method === 'Page.loadEventFired') loaded = m.params.timestamp;
  });
  await s('Runtime.enable');
  await s('Log.enable');
  await s('Network.enable');
  await s('Page.enable');
  await s('Emulation.setDeviceMetricsOverride', { width: 1400, height: 1000, deviceScaleFactor: 1, mobile: false });
  const url = 'file://' + resolve(page);
  const started = Date.now();
  await s('Page.navigate', { url });
  while (loaded === null) await sleep(20);
  const loadMs = Date.now() - started;
  const evaluate = async (expression) => {
    const r = await s('Runtime.evaluate', { expression, awaitPromise: true, returnByValue: true });
    if (r.exceptionDetails) throw new Error(expression + ': ' + JSON.stringify(r.exceptionDetails));
    return r.result.value;
  };
  const plotCount = await evaluate('window.reportReady');
  const readyMs = Date.now() - started;
  // The browser's own clock from navigation start: when text or a picture was first painted.
  const paintMs = await evaluate(`(() => { const p = performance.getEntriesByName('first-contentful-paint')[0];
      return p ? Math.round(p.startTime) : null; })()`);
  console.log(`load event after ${loadMs} ms, first contentful paint after ${paintMs} ms, ` +
    `every plot rendered after ${readyMs} ms (${plotCount} plots)`);
  check(plotCount > 0, `the page has plots (${plotCount})`);
  const empty = await evaluate(`[...document.querySelectorAll('.plot')].filter((d) => {
      const svg = d.querySelector('svg'); if (!svg) return true;
      const box = svg.getBoundingClientRect();
      return box.width < 10 || box.height < 10 || svg.querySelectorAll('path, rect, line, text').length < 5;
    }).map((d) => d.id)`);
  check(empty.length === 0, 'every plot rendered a non-empty SVG' + (empty.length ? ': empty ' + empty.join(', ') : ''));
  const rows = await evaluate(`document.querySelectorAll('#episode-table tr[data-key]').length`);
  check(rows > 0, `the episode table lists episodes (${rows})`);
  await s('Page.captureScreenshot', { format: 'png', captureBeyondViewport: true })
    .then((shot) => writeFileSync(join(outDir, 'report-full.png'), Buffer.from(shot.data, 'base64')));
  // Click the first episode that has a replay, as a user would (a real mouse event).
  const target = await evaluate(`(() => { const tr = document.querySelector('#episode-table tr.has-replay');
      if (!tr) return null; tr.scrollIntoView({ block: 'center' }); const b = tr.getBoundingClientRect();
      return { x: b.left + 40, y: b.top + b.height / 2, key: tr.dataset.key }; })()`);
  check(target !== null, 'an episode row has a replay');
  if (target) {
    const clicked = Date.now();
    for (const type of ['mousePressed', 'mouseReleased'])
      await s('Input.dispatchMouseEvent', { type, x: target.x, y: target.y, button: 'left', clickCount: 1 });
    // A page that loads its replays on demand says when the one clicked is playing.
    await evaluate('window.replayOpened || null');
    replayMs = Date.now() - clicked;
    console.log(`replay of ${target.key} playing ${replayMs} ms after the click`);
    await sleep(300);
    const t0 = await evaluate('document.getElementById("replay-time").textContent');
    await sleep(1500);
    const t1 = await evaluate('document.getElementById("replay-time").textContent');
    const title = await evaluate('document.getElementById("replay-title").textContent');
    check(title.includes('episode'), `clicking episode ${target.key} opened its replay (${title})`);
    const num = (text) => Number(text.replace(/[^0-9.]/g, ''));
    check(num(t1) > num(t0), `the replay clock advances (${t0} -> ${t1})`);
    const painted = await evaluate(`(() => { const c = document.getElementById('replay-canvas');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; const seen = new Set();
        for (let i = 0; i < d.length; i += 4 * 97) seen.add(d[i] + ',' + d[i + 1] + ',' + d[i + 2]);
        return seen.size; })()`);
    check(painted > 5, `the replay canvas is drawn (${painted} distinct colours sampled)`);
    const shot = await s('Page.captureScreenshot', { format: 'png' });
    writeFileSync(join(outDir, 'report-replay.png'), Buffer.from(shot.data, 'base64'));
  }
  // With several runs, the comparison and its rliable plots.
  const compared = await evaluate(`(() => { const h = document.querySelector('#compare-body h3');
      if (!h) return false; h.scrollIntoView(); return true; })()`);
  if (compared) {
    const shot = await s('Page.captureScreenshot', { format: 'png' });
    writeFileSync(join(outDir, 'report-comparison.png'), Buffer.from(shot.data, 'base64'));
    const rliable = await evaluate(`(() => { const p = [...document.querySelectorAll('#compare-body .plot')];
        if (!p.length) return false; p[0].scrollIntoView({ block: 'center' }); return true; })()`);
    if (rliable) {
      const shot2 = await s('Page.captureScreenshot', { format: 'png' });
      writeFileSync(join(outDir, 'report-rliable.png'), Buffer.from(shot2.data, 'base64'));
    }
  }
  await evaluate('window.scrollTo(0, 0)');
  const top = await s('Page.captureScreenshot', { format: 'png' });
  writeFileSync(join(outDir, 'report-top.png'), Buffer.from(top.data, 'base64'));
  check(problems.length === 0, 'no console error, exception or failed request' +
    (problems.length ? ':\n  ' + problems.join('\n  ') : ''));
  clearTimeout(timeout);
  writeFileSync(join(outDir, 'timing.json'), JSON.stringify({ load_ms: loadMs, first_paint_ms: paintMs,
    plots_ready_ms: readyMs, plots: plotCount, replay_open_ms: replayMs }) + '\n');
}

main().catch((e) => { failures.push(String(e.stack || e)); console.log('FAIL ' + e); }).finally(async () => {
  // Close the browser and wait for it to exit before removing its profile.
  const exited = new Promise((r) => browser.once('exit', r));
  send('Browser.close').catch(() => {});
  await Promise.race([exited, sleep(5000)]);
  if (browser.exitCode === null) { browser.kill('SIGKILL'); await Promise.race([exited, sleep(2000)]); }
  try { rmSync(profile, { recursive: true, force: true, maxRetries: 3 }); } catch (e) { console.log('note: ' + e.message); }
  console.log(`${passed} passed, ${failures.length} failed`);
  process.exit(failures.length ? 1 : 0);
});
