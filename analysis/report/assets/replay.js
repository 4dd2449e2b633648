// The report's episode replay: draws one re-simulated episode top-down on a canvas (store plan,
// the robot's map growing, route and plans, lidar rays, true and believed poses, blocks seen and
// collected, arm state) at a clock that plays, pauses, changes speed and is scrubbed along the
// event timeline. The data come from analysis/report/replay_json.cpp.
'use strict';

class ReplayPlayer {
  constructor(canvas, ui) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.ui = ui;  // {play, speed, scrub, time, state, events, title}
    this.replay = null;
    this.t = 0;
    this.playing = false;
    this.timer = null;
    ui.play.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    ui.scrub.addEventListener('input', () => this.seek(ui.scrub.value / 1000 * this.duration()));
  }

  duration() { return this.replay ? Math.max(this.replay.duration, 1e-3) : 1; }

  load(replay, title) {
    this.pause();
    this.replay = replay;
    this.mapCache = new Map();
    this.basketSets = ReplayPlayer.basketBlocks(replay.frames);
    this.ui.title.textContent = title;
    this.ui.events.innerHTML = '';
    for (const e of replay.events) {
      const div = document.createElement('div');
      div.textContent = e.t.toFixed(1).padStart(7) + ' s  ' + e.what;
      div.dataset.t = e.t;
      div.addEventListener('click', () => this.seek(e.t));
      this.ui.events.appendChild(div);
    }
    this.seek(0);
  }

  // For each frame, the blocks already in the basket: a held block that is let go while the
  // basket count rises went into the basket.
  static basketBlocks(frames) {
    const sets = [];
    let inBasket = new Set(), lastHeld = -1, lastCount = 0;
    for (const f of frames) {
      if (f.basket > lastCount && lastHeld >= 0) { inBasket = new Set(inBasket); inBasket.add(lastHeld); }
      lastCount = f.basket;
      if (f.held >= 0) lastHeld = f.held;
      sets.push(inBasket);
    }
    return sets;
  }

  play() {
    if (!this.replay) return;
    if (this.t >= this.duration()) this.t = 0;
    this.playing = true;
    this.ui.play.textContent = 'pause';
    let last = performance.now();
    this.timer = setInterval(() => {
      const now = performance.now();
      const next = this.t + (now - last) / 1000 * Number(this.ui.speed.value);
      last = now;
      if (next >= this.duration()) { this.seek(this.duration()); this.pause(); return; }
      this.seek(next);
    }, 40);
  }

  pause() {
    this.playing = false;
    this.ui.play.textContent = 'play';
    if (this.timer) clearInterval(this.timer);
    this.timer = null;
  }

  seek(t) {
    this.t = Math.min(Math.max(t, 0), this.duration());
    this.ui.scrub.value = this.t / this.duration() * 1000;
    this.ui.time.textContent = 't = ' + this.t.toFixed(1) + ' s';
    this.draw();
  }

  frameIndex(t) {
    const f = this.replay.frames;
    let lo = 0, hi = f.length - 1;
    if (hi < 0) return -1;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (f[mid].t <= t) lo = mid; else hi = mid - 1; }
    return lo;
  }

  snapshot(t) {
    let at = null;
    for (const m of this.replay.maps) if (m.t <= t + 1e-9) at = m; else break;
    return at;
  }

  // The map snapshot as an image, row iy = grid row iy (drawn in the y-up world transform).
  mapImage(snap) {
    if (!snap.grid) return null;
    if (this.mapCache.has(snap.t)) return this.mapCache.get(snap.t);
    const g = snap.grid, img = new ImageData(g.w, g.h);
    const colours = [[255, 255, 255, 255], [20, 20, 20, 255], [0, 0, 0, 0]];
    let i = 0;
    for (const token of g.cells.split(',')) {
      const [code, count] = token.split(':').map(Number);
      const c = colours[code] || colours[2];
      for (let k = 0; k < count; ++k, ++i) img.data.set(c, 4 * i);
    }
    const off = document.createElement('canvas');
    off.width = g.w; off.height = g.h;
    off.getContext('2d').putImageData(img, 0, 0);
    this.mapCache.set(snap.t, off);
    return off;
  }

  draw() {
    const r = this.replay, ctx = this.ctx, W = this.canvas.width, H = this.canvas.height;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, W, H);
    if (!r) return;
    const [cx, cy, fw, fh] = r.store.floor;
    const s = Math.min(W / fw, H / fh);
    ctx.setTransform(s, 0, 0, -s, W / 2 - s * cx, H / 2 + s * cy);  // world metres, y up
    const px = 1 / s;
    ctx.fillStyle = '#ebebeb';
    ctx.fillRect(cx - fw / 2, cy - fh / 2, fw, fh);
    const snap = this.snapshot(this.t);
    if (snap) {
      const img = this.mapImage(snap);
      if (img) {
        ctx.imageSmoothingEnabled = false;
        ctx.drawImage(img, snap.grid.x0, snap.grid.y0, snap.grid.w * snap.grid.res, snap.grid.h * snap.grid.res);
      }
    }
    const box = (b, fill) => {
      ctx.save(); ctx.translate(b.x, b.y); ctx.rotate(b.yaw);
      ctx.fillStyle = fill; ctx.fillRect(-b.w / 2, -b.h / 2, b.w, b.h); ctx.restore();
    };
    for (const b of r.store.shelves) box(b, 'rgba(150,150,150,0.45)');
    for (const b of r.store.tables) box(b, 'rgba(150,150,150,0.45)');
    for (const b of r.store.walls) box(b, '#464646');
    const line = (pts, colour, width, dash) => {
      if (!pts.length) return;
      ctx.beginPath(); ctx.setLineDash(dash ? dash.map((d) => d * px) : []);
      ctx.strokeStyle = colour; ctx.lineWidth = width * px;
      ctx.moveTo(pts[0][0], pts[0][1]);
      for (const p of pts) ctx.lineTo(p[0], p[1]);
      ctx.stroke(); ctx.setLineDash([]);
    };
    line(r.route, '#00aa00', 1.5, [6, 4]);
    for (const p of r.plans) if (p.t <= this.t) {
      line(p.raw, 'rgba(255,120,0,0.5)', 1, [3, 3]);
      line(p.smoothed, p.solved ? '#003cc8' : '#c00', 1.5);
    }
    const i = this.frameIndex(this.t);
    if (i < 0) return;
    const f = r.frames[i];
    // Lidar rays from the sensor's true place.
    const [mx, my] = r.lidar.mount, [tx, ty, tyaw] = f.truth;
    const sx = tx + mx * Math.cos(tyaw) - my * Math.sin(tyaw), sy = ty + mx * Math.sin(tyaw) + my * Math.cos(tyaw);
    ctx.strokeStyle = 'rgba(230,60,60,0.35)'; ctx.lineWidth = px;
    ctx.beginPath();
    f.lidar.forEach((cm, k) => {
      if (cm < 0) return;
      const d = cm / 100;
      const a = tyaw + r.lidar.angle_min + r.lidar.angle_step * k;
      ctx.moveTo(sx, sy); ctx.lineTo(sx + d * Math.cos(a), sy + d * Math.sin(a));
    });
    ctx.stroke();
    const upTo = r.frames.slice(0, i + 1);
    line(upTo.map((q) => q.truth), '#0050c8', 2);
    line(upTo.map((q) => q.belief), '#ff8c00', 1.5);
    const inBasket = this.basketSets[i];
    r.store.blocks.forEach((b, k) => {
      if (inBasket.has(k)) return;
      const held = k === f.held, x = held ? tx : b[0], y = held ? ty : b[1];
      ctx.fillStyle = held ? '#b8860b' : '#f5c400';
      ctx.fillRect(x - 5 * px, y - 5 * px, 10 * px, 10 * px);
      ctx.strokeStyle = '#806000'; ctx.lineWidth = px; ctx.strokeRect(x - 5 * px, y - 5 * px, 10 * px, 10 * px);
    });
    if (snap) for (const [x, y] of snap.blocks_seen) {
      ctx.strokeStyle = '#c80000'; ctx.lineWidth = 2 * px; ctx.beginPath();
      ctx.moveTo(x - 6 * px, y - 6 * px); ctx.lineTo(x + 6 * px, y + 6 * px);
      ctx.moveTo(x - 6 * px, y + 6 * px); ctx.lineTo(x + 6 * px, y - 6 * px); ctx.stroke();
    }
    const robot = (p, colour, width) => {
      ctx.strokeStyle = colour; ctx.lineWidth = width * px; ctx.beginPath();
      ctx.arc(p[0], p[1], 0.27, 0, 2 * Math.PI);
      ctx.moveTo(p[0], p[1]); ctx.lineTo(p[0] + 0.35 * Math.cos(p[2]), p[1] + 0.35 * Math.sin(p[2]));
      ctx.stroke();
    };
    robot(f.belief, '#ff8c00', 1.5);
    robot(f.truth, '#0050c8', 2.5);
    const back = r.frames[Math.max(0, i - 5)];
    if (f.collisions > back.collisions) {
      ctx.strokeStyle = '#ff0000'; ctx.lineWidth = 4 * px; ctx.beginPath();
      ctx.arc(tx, ty, 0.5, 0, 2 * Math.PI); ctx.stroke();
    }
    const arm = f.arm.length ? 'torso ' + f.arm[0].toFixed(2) + ' m, joints ' +
      f.arm.slice(1).map((q) => q.toFixed(2)).join(' ') + ' rad' : 'no arm';
    this.ui.state.textContent = 'grasp: ' + f.grasp + ' · held block: ' + (f.held >= 0 ? f.held : 'none') +
      ' · in basket: ' + f.basket + ' · base collisions: ' + f.collisions + ' · ' + arm;
    for (const div of this.ui.events.children) div.classList.toggle('past', Number(div.dataset.t) <= this.t);
  }
}

window.ReplayPlayer = ReplayPlayer;
