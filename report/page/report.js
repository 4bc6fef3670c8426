// The report page (report/report_page.hpp): draws report.json's data, embedded in the page, with
// Chart.js and, for the bit in 3D, three.js. Every number drawn is in the data as it is; what the page computes is only colours,
// normalisation of the spider graph's axes (stated on the page) and layout.
'use strict';

const data = JSON.parse(document.getElementById('bitsim-data').textContent);
const root = document.getElementById('report');
Chart.defaults.animation = false;
// A white ground under every chart, so that its figure (a PNG of the canvas) is not transparent.
Chart.register({id: 'whiteGround', beforeDraw(chart) {
  const ctx = chart.ctx;
  ctx.save();
  ctx.globalCompositeOperation = 'destination-over';
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, chart.width, chart.height);
  ctx.restore();
}});
Chart.defaults.font.size = 11;

const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf',
                 '#bcbd22', '#7f7f7f'];
const colour = (k) => palette[k % palette.length];
const number = (v, digits = 3) => (v === null || v === undefined || Number.isNaN(Number(v))) ? '–'
  : Number(v).toLocaleString('en', {maximumFractionDigits: digits});
const isStatistics = (v) => v !== null && typeof v === 'object';

function element(tag, attributes = {}, parent = root) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) {
    if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
  }
  parent.appendChild(e);
  return e;
}

// The figure a chart is saved as (figures/<name>.png): the result or sweep it belongs to, then
// what it shows.
let figurePrefix = '';
const slug = (text) => String(text).toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '');

function canvas(parent, size, name) {
  const box = element('div', {class: 'chart ' + size}, parent);
  return element('canvas', {'data-figure': slug(`${figurePrefix} ${name}`)}, box);
}

function table(parent, head, rows) {
  const t = element('table', {}, parent);
  const tr = element('tr', {}, t);
  head.forEach((h, i) => element('th', {text: h, class: i === 0 ? 'text' : ''}, tr));
  for (const row of rows) {
    const r = element('tr', {}, t);
    row.forEach((v, i) => element('td', {text: typeof v === 'number' ? number(v) : v, class: typeof v === 'number' ? '' : 'text'}, r));
  }
  return t;
}

function axis(title, extra = {}) { return Object.assign({type: 'linear', title: {display: true, text: title}}, extra); }

// Shades the warm-up (t below warmup_end_s) on a chart of time.
const warmupShade = {
  id: 'warmupShade',
  beforeDatasetsDraw(chart, args, options) {
    if (!(options.until > chart.scales.x.min)) return;
    const {ctx, chartArea: a, scales: {x}} = chart;
    const right = Math.min(x.getPixelForValue(options.until), a.right);
    ctx.save();
    ctx.fillStyle = 'rgba(0, 0, 0, 0.07)';
    ctx.fillRect(a.left, a.top, right - a.left, a.bottom - a.top);
    ctx.restore();
  },
};

function header(result, parent) {
  const h = result.header;
  table(parent, ['bit', 'motion', 'engine', 'rock', 'voxel mm', 'step °', 'warm-up rev', 'measured rev', 'flags', 'bitsim'],
        [[`${h.bit} (${number(h.diameter_mm, 1)} mm, ${h.blades} blades, ${h.cutters} cutters)`, h.motion, h.engine,
          `${h.rock.length ? h.rock.join(', ') : 'homogeneous'} (${h.rock_initial})`, h.voxel_size_mm, h.step_deg, h.warmup_revolutions,
          h.measured_revolutions, h.flags, h.bitsim_version]]);
}

// Cutter graph: a quantity's mean per cutter against its radius, its min–max as a bar, by blade.
const cutterQuantities = {
  section_mm2: 'section mm²', depth_mm: 'depth of cut mm', ft_N: 'F_t N', fn_N: 'F_n N',
  removed_volume_mm3: 'removed volume mm³', substrate_rubbing_mm3: 'substrate rubbing mm³ × steps',
};

function cutterGraph(result, parent) {
  element('h3', {text: 'Cutter graph'}, parent);
  const pick = element('select', {}, element('label', {text: 'quantity'}, parent));
  for (const [k, v] of Object.entries(cutterQuantities)) element('option', {value: k, text: v}, pick);
  const grid = element('div', {class: 'grid'}, parent);
  const chart = new Chart(canvas(grid, 'tall', 'cutter graph'), {type: 'scatter', data: {datasets: []},
    options: {maintainAspectRatio: false, scales: {x: axis('radius mm'), y: axis('')},
      plugins: {tooltip: {callbacks: {label: (c) => c.raw.label}}}}});
  const blades = [...new Set(result.cutters.map((c) => c.blade))].sort((a, b) => a - b);
  const draw = () => {
    const key = pick.value;
    const value = (c) => (isStatistics(c[key]) ? c[key].mean : c[key]);
    const datasets = blades.map((b) => ({label: `blade ${b}`, backgroundColor: colour(b - 1), borderColor: colour(b - 1),
      pointRadius: 4, data: result.cutters.filter((c) => c.blade === b).map((c) => ({x: c.radius_mm, y: value(c),
        label: `cutter ${c.id} (blade ${c.blade}, row ${c.row}): ${number(value(c))}`}))}));
    if (result.cutters.some((c) => isStatistics(c[key]))) {
      const range = [];
      for (const c of result.cutters.filter((c) => isStatistics(c[key])))
        range.push({x: c.radius_mm, y: c[key].min, label: `cutter ${c.id}: min ${number(c[key].min)}`},
                   {x: c.radius_mm, y: c[key].max, label: `cutter ${c.id}: max ${number(c[key].max)}`}, {x: c.radius_mm, y: null});
      datasets.push({label: 'min – max', data: range, showLine: true, spanGaps: false, pointRadius: 0,
                     borderColor: 'rgba(0, 0, 0, 0.25)', borderWidth: 6});
    }
    chart.data.datasets = datasets;
    chart.options.scales.y.title.text = cutterQuantities[key];
    chart.update();
  };
  pick.addEventListener('change', draw);
  draw();
  // The profile: each cutter's face centre, its face drawn to the radius axis's scale, by blade.
  new Chart(canvas(grid, 'tall', 'cutters on the profile'), {type: 'scatter', data: {datasets: blades.map((b) => ({label: `blade ${b}`,
      backgroundColor: colour(b - 1) + '55', borderColor: colour(b - 1),
      data: result.cutters.filter((c) => c.blade === b).map((c) => ({x: c.radius_mm, y: c.height_mm, d: c.diameter_mm,
        label: `cutter ${c.id} (blade ${c.blade}, row ${c.row}) at r ${number(c.radius_mm, 1)}, z ${number(c.height_mm, 1)} mm`}))}))},
    options: {maintainAspectRatio: false,
      scales: {x: axis('radius mm', {min: 0}), y: axis('height mm')},
      elements: {point: {radius: (ctx) => {
        const x = ctx.chart.scales.x;
        return x && ctx.raw ? Math.max(2, Math.abs(x.getPixelForValue(ctx.raw.d / 2) - x.getPixelForValue(0))) : 3;
      }}},
      plugins: {title: {display: true, text: 'cutters on the profile: face centres, faces to the radius scale'},
        tooltip: {callbacks: {label: (c) => c.raw.label}}}}});
}

// Load swing: every cutter's section over the measured steps as a map, and its swing in numbers.
function loadSwing(result, parent) {
  element('h3', {text: 'Load swing'}, parent);
  element('p', {class: 'note', text: 'Each cutter\'s section over the measured time (the largest in each column\'s ' +
    'steps), darker where it cuts more; beside it each cutter\'s swing, section p2p / mean, and the share of steps ' +
    'in which it removed no rock.'}, parent);
  const s = result.swing;
  let top = 0;
  for (const row of s.section_mm2) for (const v of row) if (v > top) top = v;
  const cells = [];
  s.section_mm2.forEach((row, k) => row.forEach((v, j) => {
    if (v !== null) cells.push({x: s.t_s[j], y: k, v, label: `cutter ${s.cutters[k]} at ${number(s.t_s[j])} s: ${number(v)} mm²`});
  }));
  const grid = element('div', {class: 'grid'}, parent);
  // The cells drawn as rectangles a column wide and a row high, under invisible points that
  // carry the tooltips.
  const half = s.t_s.length > 1 ? (s.t_s[s.t_s.length - 1] - s.t_s[0]) / (s.t_s.length - 1) / 2 : 0.5;
  const cellMap = {
    id: 'cellMap',
    beforeDatasetsDraw(chart) {
      const {ctx, scales: {x, y}} = chart;
      ctx.save();
      for (const cell of cells) {
        ctx.fillStyle = `rgba(20, 60, 160, ${top > 0 ? 0.05 + 0.95 * cell.v / top : 0})`;
        const left = x.getPixelForValue(cell.x - half), right = x.getPixelForValue(cell.x + half);
        const upper = y.getPixelForValue(cell.y - 0.5), lower = y.getPixelForValue(cell.y + 0.5);
        ctx.fillRect(left, Math.min(upper, lower), Math.max(1, right - left), Math.abs(lower - upper));
      }
      ctx.restore();
    },
  };
  new Chart(canvas(grid, 'tall', 'load swing map'), {type: 'scatter', plugins: [cellMap],
    data: {datasets: [{label: 'section mm²', data: cells, pointRadius: 0, hitRadius: 3}]},
    options: {maintainAspectRatio: false, plugins: {legend: {display: false},
      tooltip: {callbacks: {label: (c) => c.raw.label}}},
      scales: {x: axis('t s', {min: s.t_s[0] - half, max: s.t_s[s.t_s.length - 1] + half}),
        y: axis('cutter', {reverse: true, min: -0.5, max: s.cutters.length - 0.5,
          afterBuildTicks: (scale) => { scale.ticks = s.cutters.map((_, k) => ({value: k})); },
          ticks: {autoSkip: true, callback: (v) => s.cutters[v] ?? ''}})}}});
  const ids = result.cutters.map((c) => `${c.id}`);
  new Chart(canvas(grid, 'tall', 'load swing by cutter'), {type: 'bar', data: {labels: ids, datasets: [
      {label: 'section p2p / mean', data: result.cutters.map((c) => c.section_p2p_over_mean), backgroundColor: colour(0), yAxisID: 'y'},
      {label: 'out of the rock %', data: result.cutters.map((c) => c.out_of_rock_pct), backgroundColor: colour(3), yAxisID: 'y2'}]},
    options: {maintainAspectRatio: false, scales: {x: {title: {display: true, text: 'cutter'}},
      y: axis('p2p / mean'), y2: axis('% of steps', {position: 'right', min: 0, max: 100, grid: {drawOnChartArea: false}})}}});
}

function loadsOverTime(result, parent) {
  element('h3', {text: 'Bit loads over time'}, parent);
  element('p', {class: 'note', text: 'The warm-up is shaded; WOB split into what the cutters cut and what the ' +
    'contact parts rub.'}, parent);
  const l = result.loads;
  const grid = element('div', {class: 'grid'}, parent);
  const line = (label, values, k) => ({label, data: values.map((y, i) => ({x: l.t_s[i], y})), borderColor: colour(k),
                                       pointRadius: 0, borderWidth: 1.2});
  const charts = [
    ['WOB N', [line('WOB', l.wob_N, 0), line('cutting', l.cutting_wob_N, 2), line('rubbing', l.rubbing_wob_N, 1)]],
    ['TOB N·m', [line('TOB', l.tob_Nm, 0)]], ['side force N', [line('side force', l.side_force_N, 0)]],
    ['MSE MPa', [line('MSE', l.mse_MPa, 0)]], ['aggressiveness', [line('aggressiveness', l.aggressiveness, 0)]],
  ];
  for (const [title, datasets] of charts)
    new Chart(canvas(grid, 'small', title), {type: 'line', data: {datasets}, plugins: [warmupShade],
      options: {maintainAspectRatio: false, parsing: false, scales: {x: axis('t s'), y: axis(title)},
        plugins: {warmupShade: {until: l.warmup_end_s}}}});
}

function dynamicCurves(result, parent) {
  element('h3', {text: 'Dynamic curves'}, parent);
  const d = result.dynamic;
  element('p', {class: 'note', text: 'The motion is prescribed, so these are tendencies of the bit on that motion, ' +
    'not a dynamic simulation: the side force in the bit frame over the measured steps, its walk angle (circular ' +
    `mean ${number(d.walk_angle.mean_deg, 1)}°, circular spread ${number(d.walk_angle.spread_deg, 1)}°), TOB ` +
    `p2p / mean ${number(d.tob_p2p_over_mean)}.`}, parent);
  const l = result.loads, tr = l.trace;
  const grid = element('div', {class: 'grid'}, parent);
  const points = tr.side_force_x_N.map((x, i) => ({x, y: tr.side_force_y_N[i], measured: tr.measured[i]}))
    .filter((p) => p.measured && p.x !== null && p.y !== null);
  let reach = 1;
  for (const p of points) reach = Math.max(reach, Math.abs(p.x), Math.abs(p.y));
  new Chart(canvas(grid, 'tall', 'side force trace'), {type: 'scatter', data: {datasets: [{label: 'side force, bit frame', data: points,
      showLine: true, pointRadius: 0, borderWidth: 1, borderColor: colour(0)}]},
    options: {maintainAspectRatio: false,
      scales: {x: axis('F_x N', {min: -reach, max: reach}), y: axis('F_y N', {min: -reach, max: reach})}}});
  new Chart(canvas(grid, 'tall', 'walk angle'), {type: 'scatter', data: {datasets: [{label: 'walk angle °',
      data: tr.walk_angle_deg.map((y, i) => ({x: tr.t_s[i], y})), pointRadius: 1, borderColor: colour(4),
      backgroundColor: colour(4)}]},
    plugins: [warmupShade], options: {maintainAspectRatio: false, parsing: false,
      scales: {x: axis('t s'), y: axis('walk angle °')}, plugins: {warmupShade: {until: l.warmup_end_s}}}});
}

function rubbing(result, parent) {
  element('h3', {text: 'Rubbing'}, parent);
  const touching = result.rubbing.filter((r) => r.max_area_mm2 > 0);
  if (touching.length === 0) {
    element('p', {class: 'note', text: 'No contact part touched the rock in the measured steps.'}, parent);
    return;
  }
  table(parent, ['part', 'role', 'max area mm²', 'max penetration mm', 'max F_n N', 'mean F_n N', 'in contact %', 'rubbing work J'],
        touching.map((r) => [r.part, r.role, r.max_area_mm2, r.max_penetration_mm, r.max_fn_N, r.mean_fn_N, r.contact_pct,
                             r.rubbing_work_J]));
}

// Where the bit rubbed, in 3D (three.js): each facet of a contact part coloured by its share of
// the measured time in contact, or by its rubbing work; cutting parts and facets never in
// contact grey. The colour stops come with the data (the coloured PLY uses the same).
function rubbingView(result, parent) {
  const v = result.rubbing_view;
  element('h3', {text: 'Where the bit rubbed'}, parent);
  if (!v) {
    element('p', {class: 'note', text: 'This result has no rubbing map (bit_rubbing.vtp): a sweep\'s set, or a result ' +
      'of an older bitsim. Run the case with simulate to see it.'}, parent);
    return;
  }
  const quantities = {contact_share_pct: 'share of the measured time in contact %', rubbing_work_J: 'rubbing work J'};
  const pick = element('select', {}, element('label', {text: 'colour by'}, parent));
  for (const [k, text] of Object.entries(quantities)) element('option', {value: k, text}, pick);
  element('p', {class: 'note', text: 'The bit in its own frame, face down; drag to turn, wheel to zoom, right-drag to ' +
    'pan; hover a facet for its part and numbers. Also in the results folder as bit_rubbing.vtp (ParaView) and ' +
    'bit_rubbing.ply (coloured by the share of time in contact).'}, parent);
  const box = element('div', {class: 'view3d'}, parent);
  const drawing = element('canvas', {'data-figure': slug(`${figurePrefix} rubbing map`)}, box);
  const tip = element('div', {class: 'tip'}, box);
  const legend = element('div', {class: 'legend'}, parent);
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({canvas: drawing, antialias: true, preserveDrawingBuffer: true});
  } catch (e) {
    box.remove();
    element('p', {class: 'note', text: 'This browser draws no WebGL: the 3D view is not shown (open bit_rubbing.vtp ' +
      'in ParaView).'}, parent);
    return;
  }
  renderer.setClearColor(0xffffff);
  const triangles = v.part.length;
  const positions = new Float32Array(9 * triangles), colours = new Float32Array(9 * triangles);
  for (let t = 0; t < triangles; ++t)
    for (let k = 0; k < 3; ++k) {
      const corner = v.triangles[3 * t + k];
      for (let a = 0; a < 3; ++a) positions[9 * t + 3 * k + a] = v.positions[3 * corner + a];
    }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  geometry.computeVertexNormals();  // unshared corners: flat facets
  geometry.computeBoundingSphere();
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({vertexColors: THREE.VertexColors,
                                                                    side: THREE.DoubleSide})));
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const {center, radius} = geometry.boundingSphere;
  const camera = new THREE.PerspectiveCamera(30, 1, radius / 100, radius * 20);
  camera.up.set(0, 0, 1);
  // From below and a little aside (the face, its blades and the gauge pads at once), far enough
  // for the bit's bounding sphere to fill the height of the view.
  const away = new THREE.Vector3(0.35, -0.5, -0.8).normalize().multiplyScalar(radius / Math.sin(15 * Math.PI / 180));
  camera.position.copy(center).add(away);
  const light = new THREE.DirectionalLight(0xffffff, 0.6);
  camera.add(light);
  scene.add(camera);
  const controls = new THREE.OrbitControls(camera, drawing);
  controls.target.copy(center);
  const render = () => renderer.render(scene, camera);
  const resize = () => {
    renderer.setSize(box.clientWidth, box.clientHeight, false);
    camera.aspect = box.clientWidth / Math.max(1, box.clientHeight);
    camera.updateProjectionMatrix();
    render();
  };
  controls.addEventListener('change', render);
  controls.update();
  const rgbOf = (share) => {
    if (!(share > 0)) return v.never_in_contact_rgb;
    const stops = v.colour_scale, s = Math.min(share, stops[stops.length - 1].share_pct);
    let i = 1;
    while (i + 1 < stops.length && stops[i].share_pct < s) ++i;
    const lo = stops[i - 1], hi = stops[i], w = (s - lo.share_pct) / (hi.share_pct - lo.share_pct);
    return lo.rgb.map((c, k) => c + w * (hi.rgb[k] - c));
  };
  const draw = () => {
    const key = pick.value;
    const values = v[key];
    let top = 0;
    for (let t = 0; t < triangles; ++t) if (v.parts[v.part[t]].contact_part) top = Math.max(top, values[t]);
    // Work on the share's scale: the largest a facet took is the top stop.
    const scale = key === 'contact_share_pct' || top === 0 ? 1 : v.colour_scale[v.colour_scale.length - 1].share_pct / top;
    for (let t = 0; t < triangles; ++t) {
      const rgb = v.parts[v.part[t]].contact_part ? rgbOf(values[t] * scale) : v.never_in_contact_rgb;
      for (let k = 0; k < 3; ++k) for (let a = 0; a < 3; ++a) colours[9 * t + 3 * k + a] = rgb[a] / 255;
    }
    geometry.attributes.color.needsUpdate = true;
    legend.replaceChildren();
    const gradient = v.colour_scale.map((stop) => `rgb(${stop.rgb.join(',')}) ${stop.share_pct}%`).join(', ');
    element('span', {text: 'never in contact', class: 'swatch', style: `background: rgb(${v.never_in_contact_rgb.join(',')})`}, legend);
    element('span', {text: '0', class: 'end'}, legend);
    element('span', {class: 'bar', style: `background: linear-gradient(to right, ${gradient})`}, legend);
    element('span', {text: key === 'contact_share_pct' ? '100 %' : `${number(top)} J`, class: 'end'}, legend);
    render();
  };
  const ray = new THREE.Raycaster(), pointer = new THREE.Vector2();
  drawing.addEventListener('mousemove', (event) => {
    const r = drawing.getBoundingClientRect();
    pointer.set(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(pointer, camera);
    const hit = ray.intersectObjects(scene.children)[0];
    if (!hit) { tip.textContent = ''; return; }
    const t = hit.faceIndex, part = v.parts[v.part[t]];
    tip.textContent = part.contact_part
      ? `${part.name}: in contact ${number(v.contact_share_pct[t], 2)} % of the time, rubbing work ${number(v.rubbing_work_J[t])} J`
      : `${part.name} (cuts)`;
  });
  pick.addEventListener('change', draw);
  window.addEventListener('resize', resize);
  draw();
  resize();
}

function flags(result, parent) {
  const counts = {};
  for (const f of result.flags) counts[f.reason] = (counts[f.reason] || 0) + 1;
  element('h3', {text: `Flags (${result.flags.length})`}, parent);
  const r = result.refinement;
  if (!r) {
    if (result.flags.length) table(parent, ['reason', 'count'], Object.entries(counts));
    return;
  }
  // A refined result: what the exact engine made of each flag of the voxel run.
  element('p', {class: 'note', text: `refine re-ran ${r.refined_flags} of the voxel run's ${r.flags} flags on the ` +
    `exact engine: ${r.real_flags} real (the exact engine removes rock there, or finds contact), ` +
    `${r.refined_flags - r.real_flags} not. These loads are the voxel run's with the refined flags' parts' records ` +
    'replaced by the exact ones.'}, parent);
  table(parent, ['reason', 'flags', 'refined', 'real', 'not real'],
        r.by_reason.map((b) => [b.reason, b.flags, b.refined, b.real, b.refined - b.real]));
  const loads = [['mean WOB N', 'wob_N'], ['mean TOB N·m', 'tob_Nm'], ['mean side force N', 'side_force_N'], ['mean MSE MPa', 'mse_MPa']];
  table(parent, ['load', 'voxel', 'refined'], loads.map(([label, key]) => [label, r.loads.voxel?.[key] ?? null,
                                                                           r.loads.refined?.[key] ?? null]));
  const holder = element('div', {class: 'scroll'}, parent);
  const value = (v, cuts) => (v ? (cuts ? v.removed_volume_mm3 : v.max_penetration_mm) : null);
  const verdict = (f) => (f.real === null ? 'not refined' : f.real ? 'yes' : 'no');
  table(holder, ['part', 'reason', 't₀ s', 't₁ s', 'voxel', 'exact', 'of', 'real', 'could move N'],
        [...r.rows].sort((a, b) => (b.real === true) - (a.real === true)).map((f) => {
          const cuts = f.reason === 'thin_chip' || f.reason === 'rock_sliver';
          return [f.part, f.reason, f.t0_s, f.t1_s, value(f.voxel, cuts), value(f.exact, cuts),
                  cuts ? 'removed mm³' : 'penetration mm', verdict(f), f.effect?.force_N ?? null];
        }));
}

// Spider graph of several results: each axis divided by its largest value over the results.
function spider(results) {
  element('h2', {text: 'Designs side by side'});
  const names = [...new Set(results.flatMap((r) => Object.keys(r.metrics)))];
  element('p', {class: 'note', text: 'Each axis is divided by its largest value over the results shown (1 = the ' +
    'largest). The numbers and their formulas are in report.json.'});
  const value = (r, n) => r.metrics[n]?.value ?? null;
  const largest = names.map((n) => Math.max(...results.map((r) => Math.abs(value(r, n) ?? 0)), 1e-300));
  new Chart(canvas(root, 'tall', 'spider graph'), {type: 'radar', data: {labels: names, datasets: results.map((r, k) => ({
      label: r.header.folder, borderColor: colour(k), backgroundColor: colour(k) + '22', spanGaps: false,
      data: names.map((n, i) => (value(r, n) === null ? null : Math.abs(value(r, n)) / largest[i]))}))},
    options: {maintainAspectRatio: false, scales: {r: {min: 0, max: 1}}}});
  metricsTable(results, root);
}

// The metrics of `results` with their formulas (a metric a result has not is '–').
function metricsTable(results, parent) {
  const names = [...new Set(results.flatMap((r) => Object.keys(r.metrics)))];
  const formula = (n) => results.map((r) => r.metrics[n]?.formula).find((f) => f) ?? '';
  table(parent, ['metric', ...results.map((r) => r.header.folder), 'formula'],
        names.map((n) => [n, ...results.map((r) => r.metrics[n]?.value ?? null), formula(n)]));
}

const xTitleOf = (s) => (s.x === 'doc_per_rev_mm' ? 'the depth of cut (the ROP, or the RPM)' : s.x);

// A sweep: the rubbing curves against the depth of cut per revolution, and its sets ranked.
function sweep(s) {
  element('h2', {text: `Sweep ${s.folder}`});
  element('p', {class: 'note', text: `Swept: ${s.keys.join(', ')}. The largest contact area is ${s.largest_contact_area}; ` +
    `one curve per value of the swept keys other than the one along ${xTitleOf(s)}.`});
  const grid = element('div', {class: 'grid'});
  const xTitle = s.x === 'doc_per_rev_mm' ? 'depth of cut mm / rev' : s.x;
  for (const [key, title] of [['largest_contact_area_mm2', 'largest contact area mm²'], ['rubbing_wob_pct', 'rubbing % of WOB']])
    new Chart(canvas(grid, '', title), {type: 'line', data: {datasets: s.curves.map((c, k) => ({label: c.label, borderColor: colour(k),
        backgroundColor: colour(k), data: c.points.map((p) => ({x: p.x, y: p[key], set: p.set}))}))},
      options: {maintainAspectRatio: false, parsing: false, scales: {x: axis(xTitle), y: axis(title)},
        plugins: {tooltip: {callbacks: {label: (c) => `set ${c.raw.set}: ${number(c.raw.y)}`}}}}});
  const columns = Object.keys(s.rows[0]?.values ?? {});
  const controls = element('p');
  const pick = element('select', {}, element('label', {text: 'rank the sets by'}, controls));
  for (const c of columns) element('option', {value: c, text: c}, pick);
  const order = element('select', {}, element('label', {text: ' '}, controls));
  element('option', {value: 'asc', text: 'smallest first'}, order);
  element('option', {value: 'desc', text: 'largest first'}, order);
  const holder = element('div');
  const draw = () => {
    holder.replaceChildren();
    const sign = order.value === 'asc' ? 1 : -1;
    // Sets without the value (failed, not run) last either way.
    const rows = [...s.rows].sort((a, b) => {
      const u = a.values[pick.value], v = b.values[pick.value];
      if (u === null || v === null) return (u === null) - (v === null);
      return sign * (u - v);
    });
    table(holder, ['set', ...s.keys, 'status', ...columns],
          rows.map((r) => [r.set, ...s.keys.map((k) => r.keys[k]), r.status, ...columns.map((c) => r.values[c])]));
  };
  pick.value = 'rubbing_wob_pct';
  pick.addEventListener('change', draw);
  order.addEventListener('change', draw);
  draw();
}

document.getElementById('subtitle').textContent =
  [...data.results.map((r) => r.header.folder), ...data.sweeps.map((s) => s.folder)].join(' · ');
data.sweeps.forEach((s, k) => { figurePrefix = `sweep ${k + 1}`; sweep(s); });
figurePrefix = 'results';
if (data.results.length > 1) spider(data.results);
if (data.results.length === 1) {
  element('h2', {text: 'Metrics'});
  metricsTable(data.results, root);
}
data.results.forEach((result, k) => {
  figurePrefix = `result ${k + 1}`;
  const section = element('section');
  element('h2', {text: result.header.folder}, section);
  header(result, section);
  cutterGraph(result, section);
  loadSwing(result, section);
  loadsOverTime(result, section);
  dynamicCurves(result, section);
  rubbing(result, section);
  rubbingView(result, section);
  flags(result, section);
});

document.body.dataset.drawn = 'yes';  // every chart made: what the tests look for

// Opened as index.html#figures (by `bitsim report`, in headless Chromium): every chart as a PNG
// data URL in the page, for the command to write into figures/.
if (location.hash === '#figures')
  for (const c of document.querySelectorAll('canvas[data-figure]'))
    element('pre', {class: 'bitsim-figure', 'data-name': c.dataset.figure, text: c.toDataURL('image/png')}, document.body);
