// The viewer page: panels of one mesh, each coloured by a layer, linked cameras, picking, a
// histogram per panel that picks the facets of a bin. Data: the manifest and one base64 blob
// of little-endian arrays (meshes/viewer/write_viewer_page.py).
(function () {
  "use strict";
  const manifest = JSON.parse(document.getElementById("viewer-manifest").textContent);
  const raw = atob(document.getElementById("viewer-data").textContent.trim());
  const bytes = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
  const TYPES = { f4: Float32Array, u4: Uint32Array, i4: Int32Array };
  const array = (spec) => new TYPES[spec[2]](bytes.buffer, spec[0], spec[1]);

  const positions = array(manifest.positions), faces = array(manifest.faces);
  const original = array(manifest.original);
  const exact = manifest.exact ? array(manifest.exact) : null;
  const layers = manifest.layers.map((l) => Object.assign({}, l, { values: array(l.array) }));
  const nf = manifest.facets;

  // colour maps: viridis (thickness), magma (local error), a 20-colour palette (segments)
  const VIRIDIS = ["#440154", "#482475", "#414487", "#355f8d", "#2a788e", "#21918c", "#22a884",
    "#44bf70", "#7ad151", "#bddf26", "#fde725"];
  const MAGMA = ["#000004", "#180f3d", "#440f76", "#721f81", "#9e2f7f", "#cd4071", "#f1605d",
    "#fd9668", "#feca8d", "#fcfdbf"];
  const PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
    "#7f7f7f", "#bcbd22", "#17becf", "#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5",
    "#c49c94", "#f7b6d2", "#c7c7c7", "#dbdb8d", "#9edae5"];
  const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
  const ramps = { thickness: VIRIDIS.map(rgb), error: MAGMA.map(rgb) };
  const palette = PALETTE.map(rgb);
  const NONE = [0.75, 0.75, 0.75], FADED = [0.9, 0.9, 0.9];
  function ramp(kind, t) {
    const stops = ramps[kind], x = Math.min(1, Math.max(0, t)) * (stops.length - 1);
    const i = Math.min(stops.length - 2, Math.floor(x)), f = x - i;
    return [0, 1, 2].map((c) => stops[i][c] * (1 - f) + stops[i + 1][c] * f);
  }

  // colour limits: each layer's 1st-99th percentiles, or shared by the layers of its kind
  function limits(layer) {
    if (document.getElementById("scale").value === "own" || layer.kind === "segments") return layer.range;
    let low = Infinity, high = -Infinity;
    for (const other of layers) {
      if (other.kind === layer.kind && other.range) {
        low = Math.min(low, other.range[0]);
        high = Math.max(high, other.range[1]);
      }
    }
    return isFinite(low) ? [low, high] : null;
  }
  const unit = (kind) => (kind === "error" ? "local error R, %" : kind === "thickness" ?
    "thickness (radius), mesh units" : "");
  const shown = (kind, v) => (kind === "error" ? (100 * v).toPrecision(3) + "%" : kind === "segments" ?
    String(v) : Number(v).toPrecision(4));

  // geometry: one position attribute, expanded per facet so that colours are per facet
  const corner = new Float32Array(nf * 9);
  for (let f = 0; f < nf; f++) {
    for (let k = 0; k < 3; k++) {
      const v = faces[3 * f + k];
      corner.set(positions.subarray(3 * v, 3 * v + 3), 9 * f + 3 * k);
    }
  }
  const position = new THREE.BufferAttribute(corner, 3);
  const radius = manifest.diagonal / 2 || 1;
  const camera = new THREE.PerspectiveCamera(35, 1, radius / 100, radius * 100);
  const target = new THREE.Vector3(0, 0, 0);
  // the whole bounding sphere in view, whatever the panels' shape
  function resetView() {
    const half = THREE.MathUtils.degToRad(camera.fov) / 2;
    const narrow = Math.min(half, Math.atan(Math.tan(half) * camera.aspect));
    const distance = 1.05 * radius / Math.sin(narrow);
    camera.position.set(0, -0.95, 0.31).normalize().multiplyScalar(distance);
    camera.up.set(0, 0, 1);
    camera.lookAt(target);
    for (const panel of panels) panel.controls.update();
  }

  let picked = null;  // {layer, low, high}: the facets of a histogram bin, shown in every panel
  const panels = [];

  function makePanel(index) {
    const root = document.createElement("div");
    root.className = "panel";
    root.innerHTML = '<div class="bar"><select class="layer"></select><span class="count"></span></div>' +
      '<canvas class="view"></canvas><div class="colorbar"><span class="low"></span><canvas width="256" height="1"></canvas>' +
      '<span class="high"></span><span class="unit"></span></div><canvas class="hist"></canvas>';
    const select = root.querySelector("select.layer");
    layers.forEach((l, i) => select.add(new Option(l.name, String(i))));
    const thickness = layers.map((l, i) => [l, i]).filter(([l]) => l.kind === "thickness");
    select.value = String((thickness[index % Math.max(1, thickness.length)] || [null, 0])[1]);
    const canvas = root.querySelector("canvas.view");
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xffffff);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 2.2));
    const light = new THREE.DirectionalLight(0xffffff, 1.2);
    scene.add(light);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", position);
    geometry.setAttribute("color", new THREE.BufferAttribute(new Float32Array(nf * 9), 3));
    geometry.computeVertexNormals();
    const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ vertexColors: true, flatShading: true, side: THREE.DoubleSide }));
    scene.add(mesh);
    const controls = new THREE.OrbitControls(camera, canvas);
    controls.target = target;
    controls.addEventListener("change", renderAll);
    const panel = { root, select, canvas, renderer, scene, light, mesh, controls, index };
    select.addEventListener("change", () => { paint(panel); renderAll(); });
    canvas.addEventListener("click", (event) => {
      if (event.detail > 1) return;
      const info = pick(panel, event.clientX, event.clientY);
      document.getElementById("info").textContent = info ? info.text : "no facet under the pointer";
    });
    root.querySelector("canvas.hist").addEventListener("click", (event) => histogramClick(panel, event));
    return panel;
  }

  function layerOf(panel) { return layers[Number(panel.select.value)]; }

  function paint(panel) {
    const layer = layerOf(panel), colors = panel.mesh.geometry.attributes.color.array;
    const range = limits(layer);
    for (let f = 0; f < nf; f++) {
      const v = layer.values[f];
      let c;
      if (layer.kind === "segments") c = v < 0 ? NONE : palette[v % palette.length];
      else if (!isFinite(v) || !range) c = NONE;
      else c = ramp(layer.kind, (v - range[0]) / ((range[1] - range[0]) || 1));
      if (picked && !inBin(picked, f)) c = FADED;
      for (let k = 0; k < 3; k++) colors.set(c, 9 * f + 3 * k);
    }
    panel.mesh.geometry.attributes.color.needsUpdate = true;
    const count = panel.root.querySelector(".count");
    count.textContent = layer.kind === "segments" ? layer.count + " segments" : "";
    drawColorbar(panel, layer, range);
    drawHistogram(panel, layer, range);
  }

  function inBin(bin, f) {
    const v = bin.layer.values[f];
    return isFinite(v) && v >= bin.low && (v < bin.high || (bin.last && v <= bin.high));
  }

  function drawColorbar(panel, layer, range) {
    const bar = panel.root.querySelector(".colorbar"), canvas = bar.querySelector("canvas");
    bar.style.visibility = layer.kind === "segments" || !range ? "hidden" : "visible";
    if (layer.kind === "segments" || !range) return;
    const context = canvas.getContext("2d");
    for (let x = 0; x < canvas.width; x++) {
      const c = ramp(layer.kind, x / (canvas.width - 1)).map((u) => Math.round(255 * u));
      context.fillStyle = `rgb(${c[0]},${c[1]},${c[2]})`;
      context.fillRect(x, 0, 1, canvas.height);
    }
    bar.querySelector(".low").textContent = shown(layer.kind, range[0]);
    bar.querySelector(".high").textContent = shown(layer.kind, range[1]);
    bar.querySelector(".unit").textContent = unit(layer.kind);
  }

  const BINS = 40;
  function drawHistogram(panel, layer, range) {
    const canvas = panel.root.querySelector("canvas.hist");
    canvas.width = canvas.clientWidth || 300;
    canvas.height = canvas.clientHeight || 90;
    const context = canvas.getContext("2d");
    context.clearRect(0, 0, canvas.width, canvas.height);
    panel.bins = null;
    if (layer.kind === "segments" || !range) return;
    const counts = new Array(BINS).fill(0), width = (range[1] - range[0]) / BINS || 1;
    for (const v of layer.values) {
      if (!isFinite(v)) continue;
      counts[Math.min(BINS - 1, Math.max(0, Math.floor((v - range[0]) / width)))] += 1;
    }
    const top = Math.max(...counts) || 1, w = canvas.width / BINS;
    counts.forEach((n, i) => {
      const c = ramp(layer.kind, (i + 0.5) / BINS).map((u) => Math.round(255 * u));
      const chosen = picked && picked.panel === panel.index && picked.bin === i;
      context.fillStyle = chosen ? "#d62728" : `rgb(${c[0]},${c[1]},${c[2]})`;
      const h = (canvas.height - 14) * n / top;
      context.fillRect(i * w + 1, canvas.height - 12 - h, w - 2, h);
    });
    context.fillStyle = "#555";
    context.font = "10px sans-serif";
    context.fillText(`facets per bin, ${unit(layer.kind)} (values outside the colour range in the end bins)`, 4, canvas.height - 2);
    panel.bins = { low: range[0], width };
  }

  function histogramClick(panel, event) {
    if (!panel.bins) return;
    const box = event.target.getBoundingClientRect();
    const bin = Math.min(BINS - 1, Math.floor((event.clientX - box.left) / box.width * BINS));
    if (picked && picked.panel === panel.index && picked.bin === bin) picked = null;
    else picked = { panel: panel.index, bin, layer: layerOf(panel), last: bin === BINS - 1,
      low: bin === 0 ? -Infinity : panel.bins.low + bin * panel.bins.width,
      high: bin === BINS - 1 ? Infinity : panel.bins.low + (bin + 1) * panel.bins.width };
    let n = 0;
    if (picked) for (let f = 0; f < nf; f++) n += inBin(picked, f);
    document.getElementById("info").textContent = picked ?
      `${n} facets in bin ${bin + 1} of ${layerOf(panel).name}, shown in colour in every panel` : "";
    panels.forEach(paint);
    renderAll();
  }

  function pick(panel, clientX, clientY) {
    const box = panel.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2((clientX - box.left) / box.width * 2 - 1, -((clientY - box.top) / box.height) * 2 + 1);
    const raycaster = new THREE.Raycaster();
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObject(panel.mesh)[0];
    if (!hit) return null;
    const f = hit.faceIndex, values = {};
    const lines = [`facet ${original[f]}` + (nf < manifest.facets_original ? ` (drawn facet ${f} of the decimation)` : "")];
    if (exact) lines.push(`exact thickness ${shown("thickness", exact[f])}`);
    for (const layer of layers) {
      const v = layer.values[f];
      values[layer.name] = v;
      let line = `${layer.name}: ${isFinite(v) ? shown(layer.kind, v) : "no value"}`;
      if (exact && layer.kind === "thickness" && isFinite(v)) line += `  (error vs exact ${(100 * Math.abs(v - exact[f]) / exact[f]).toPrecision(3)}%)`;
      lines.push(line);
    }
    return { facet: original[f], drawn: f, values, text: lines.join("\n") };
  }

  function renderAll() {
    for (const panel of panels) {
      panel.light.position.copy(camera.position);
      panel.renderer.render(panel.scene, camera);
    }
  }

  function layout() {
    const count = Number(document.getElementById("panel-count").value);
    while (panels.length < count) {
      const panel = makePanel(panels.length);
      document.getElementById("panels").appendChild(panel.root);
      panels.push(panel);
    }
    while (panels.length > count) {
      const panel = panels.pop();
      panel.controls.dispose();
      panel.renderer.dispose();
      panel.root.remove();
    }
    for (const panel of panels) {
      const w = panel.canvas.clientWidth, h = panel.canvas.clientHeight;
      panel.renderer.setSize(w, h, false);
      camera.aspect = w / h;
      paint(panel);
    }
    camera.updateProjectionMatrix();
    if (!viewed) { resetView(); viewed = true; }
    renderAll();
  }
  let viewed = false;

  document.getElementById("note").textContent = manifest.note +
    (nf < manifest.facets_original ? ` Drawn decimated for display: ${nf.toLocaleString()} of ${manifest.facets_original.toLocaleString()} facets, each showing the values of the nearest facet of the mesh.` : "");
  const links = document.getElementById("links");
  for (const [label, href] of manifest.links) {
    const a = document.createElement("a");
    a.textContent = label;
    a.href = href;
    links.appendChild(a);
  }
  document.getElementById("footer").textContent = `${manifest.facets_original.toLocaleString()} facets, ` +
    `${layers.length} layers; three.js r${THREE.REVISION}, vendored; this page needs no server.`;
  document.getElementById("panel-count").addEventListener("change", layout);
  document.getElementById("scale").addEventListener("change", () => { panels.forEach(paint); renderAll(); });
  document.getElementById("reset-view").addEventListener("click", () => { resetView(); renderAll(); });
  window.addEventListener("resize", layout);
  layout();

  // for tests and for scripting from the console
  window.thicknessViewer = {
    manifest, layers, panels, camera,
    setLayer(panelIndex, name) {
      const i = layers.findIndex((l) => l.name === name);
      if (i < 0) throw new Error(`no layer ${name}`);
      panels[panelIndex].select.value = String(i);
      paint(panels[panelIndex]);
      renderAll();
    },
    pick(panelIndex, clientX, clientY) { return pick(panels[panelIndex], clientX, clientY); },
    render: renderAll,
    ready: true,
  };
})();
