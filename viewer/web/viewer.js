// The lesson page's viewer: the scene descriptions written by viewer/web_export.py, drawn with WebGL2
// as viewer/render/renderer.py draws them (the same shaders, meshes, light, text masks and order).
//
// Column vectors and column-major 4x4 matrices (Float32Array(16), m[col * 4 + row]), as in GLSL.
// The hash picks what is shown: #step=N (1-based), azimuth=DEG and elevation=DEG (the orbit camera
// about each view's pivot), t=SECONDS (the animation held at that moment; t=still: at the moment of
// the step's still picture), webgl=0 (the still
// pictures only), fit=0 (the frame at its own size, not scaled to the window).
"use strict";
(function () {
  const ORBIT_DEG_PER_PIXEL = 0.4, MAX_ELEVATION = 89.0; // viewer/orbit.py
  const CAPTION_MARGIN = 8; // viewer/render/renderer.py's _CAPTION_MARGIN
  const SWIPE_PIXELS = 50;

  const stage = document.getElementById("stage");
  const canvas = document.getElementById("scene");
  const still = document.getElementById("still");
  const statusLine = document.getElementById("status");
  const stepTitle = document.getElementById("step-title");
  const W = Number(stage.dataset.width), H = Number(stage.dataset.height);
  const STILLS = JSON.parse(document.getElementById("stills").textContent);
  const COUNT = STILLS.stills.length;

  // What a test (or a curious student, in the console) reads: window.lessonPage.
  const page = {
    ready: false, webgl: false, why: "", step: 0, frame: 0, frames: 1, draws: 0, firstFrameMs: null,
    next: () => show(page.step + 1), previous: () => show(page.step - 1), replay: () => show(page.step),
  };
  window.lessonPage = page;

  const orbit = { az: 0.0, el: 0.0 }; // the drag's turn, degrees, added to each view's own
  let hash = readHash();
  let data = null, bytes = null, gl = null, programs = null;
  let stepStart = performance.now(), dirty = true;

  function readHash() {
    const values = {};
    for (const part of location.hash.replace(/^#/, "").split("&")) {
      const [key, value] = part.split("=");
      if (key) values[decodeURIComponent(key)] = decodeURIComponent(value || "");
    }
    const number = (key) => (key in values && values[key] !== "" && isFinite(Number(values[key])) ? Number(values[key]) : null);
    return {
      step: number("step"), azimuth: number("azimuth"), elevation: number("elevation"),
      t: values.t === "still" ? "still" : number("t"),
      webgl: values.webgl !== "0", fit: values.fit !== "0",
    };
  }

  // -- the steps ---------------------------------------------------------------------------

  function show(index) {
    index = Math.min(Math.max(Math.round(index), 0), COUNT - 1);
    if (index !== page.step) {
      page.step = index;
      const params = location.hash.replace(/^#/, "").split("&").filter((p) => p && !p.startsWith("step="));
      history.replaceState(null, "", "#" + ["step=" + (index + 1)].concat(params).join("&"));
    }
    orbit.az = orbit.el = 0.0;
    stepStart = performance.now();
    dirty = true;
    stepTitle.textContent = STILLS.titles[index] + "  (" + (index + 1) + "/" + COUNT + ")";
    document.getElementById("previous").disabled = index === 0;
    document.getElementById("next").disabled = index === COUNT - 1;
    if (!page.webgl && !canvas.hidden) return; // WebGL2 may still come: the canvas draws the step
    if (!page.webgl) showStill(index);
  }

  function showStill(index) { // the step's still picture, counted as drawn once the browser has decoded it
    still.src = STILLS.stills[index];
    still.decode().then(() => {
      page.draws += 1;
      page.ready = true;
    }, () => {});
  }

  function fallback(why) {
    page.webgl = false;
    page.why = why;
    canvas.hidden = true;
    still.hidden = false;
    statusLine.textContent = why + " This is each step's still picture; it cannot be turned.";
    statusLine.className = "why";
    fit();
    showStill(page.step);
  }

  function fit() {
    const header = document.querySelector("header").offsetHeight;
    const room = Math.max(innerHeight - header - statusLine.offsetHeight - 16, 100);
    const scale = hash.fit ? Math.min((innerWidth - 20) / W, room / H) : 1.0;
    for (const element of [canvas, still]) {
      element.style.width = W * scale + "px";
      element.style.height = H * scale + "px";
    }
  }

  // -- the data --------------------------------------------------------------------------

  async function inflate(text) {
    const packed = Uint8Array.from(atob(text.trim()), (c) => c.charCodeAt(0));
    const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream("deflate"));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }

  const floats = (offset, count) => new Float32Array(bytes.buffer, bytes.byteOffset + offset, count);

  // -- matrices --------------------------------------------------------------------------

  function multiply(a, b) { // a * b
    const m = new Float32Array(16);
    for (let c = 0; c < 4; c++) {
      for (let r = 0; r < 4; r++) {
        let s = 0.0;
        for (let k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
        m[c * 4 + r] = s;
      }
    }
    return m;
  }

  function rigidEye(V) { // the eye of a view matrix [R t]: -R^T t
    return [0, 1, 2].map((i) => -(V[i * 4] * V[12] + V[i * 4 + 1] * V[13] + V[i * 4 + 2] * V[14]));
  }

  function worldFromEye(V, p) { // R^T (p - t): an eye-space point in world space
    const q = [p[0] - V[12], p[1] - V[13], p[2] - V[14]];
    return [0, 1, 2].map((i) => V[i * 4] * q[0] + V[i * 4 + 1] * q[1] + V[i * 4 + 2] * q[2]);
  }

  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => { const n = Math.hypot(a[0], a[1], a[2]); return [a[0] / n, a[1] / n, a[2] / n]; };

  function lookAt(eye, target) { // viewer/camera.py's look_at, up = +y
    const forward = unit(sub(target, eye));
    let right = cross(forward, [0, 1, 0]);
    if (Math.hypot(...right) < 1e-12) right = cross(forward, [0, 0, -1]);
    right = unit(right);
    const up = cross(right, forward);
    const V = new Float32Array(16);
    for (let i = 0; i < 3; i++) {
      V[i * 4] = right[i]; V[i * 4 + 1] = up[i]; V[i * 4 + 2] = -forward[i];
    }
    V[12] = -dot(right, eye); V[13] = -dot(up, eye); V[14] = dot(forward, eye); V[15] = 1.0;
    return V;
  }

  function angles(V, pivot) { // azimuth, elevation (degrees) and distance of the eye about the pivot
    const o = sub(rigidEye(V), pivot);
    const d = Math.hypot(o[0], o[1], o[2]);
    return [Math.atan2(o[0], o[2]) * 180 / Math.PI, Math.asin(Math.max(-1, Math.min(1, o[1] / d))) * 180 / Math.PI, d];
  }

  function orbited(V, pivot) { // the view turned by the hash's angles and the drag's, as viewer/orbit.py
    if (hash.azimuth === null && hash.elevation === null && orbit.az === 0 && orbit.el === 0) return V;
    let [az, el, d] = angles(V, pivot);
    az = (hash.azimuth !== null ? hash.azimuth : az) + orbit.az;
    el = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, (hash.elevation !== null ? hash.elevation : el) + orbit.el));
    const a = az * Math.PI / 180, e = el * Math.PI / 180;
    const eye = [pivot[0] + d * Math.cos(e) * Math.sin(a), pivot[1] + d * Math.sin(e), pivot[2] + d * Math.cos(e) * Math.cos(a)];
    return lookAt(eye, pivot);
  }

  function normalMatrix(M) { // the cofactor matrix of M's 3x3 part (renderer.normal_matrices), and det > 0
    const a = [0, 1, 2].map((r) => [M[r], M[4 + r], M[8 + r]]); // rows of A
    const scale = Math.max(...a.flat().map(Math.abs)) || 1.0;
    const rows = a.map((row) => row.map((v) => v / scale));
    const cof = [cross(rows[1], rows[2]), cross(rows[2], rows[0]), cross(rows[0], rows[1])];
    const N = new Float32Array(9);
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) N[c * 3 + r] = cof[r][c];
    return [N, dot(rows[0], cof[0]) > 0.0];
  }

  function project(PV, p, w, h) { // window pixels from the top-left, and whether p is in front of the eye
    const x = PV[0] * p[0] + PV[4] * p[1] + PV[8] * p[2] + PV[12];
    const y = PV[1] * p[0] + PV[5] * p[1] + PV[9] * p[2] + PV[13];
    const cw = PV[3] * p[0] + PV[7] * p[1] + PV[11] * p[2] + PV[15];
    return [(x / cw + 1.0) * 0.5 * w, (1.0 - y / cw) * 0.5 * h, cw > 0.0];
  }

  // -- WebGL -----------------------------------------------------------------------------

  function compile(name, [vertexSource, fragmentSource]) {
    const program = gl.createProgram();
    for (const [type, source] of [[gl.VERTEX_SHADER, vertexSource], [gl.FRAGMENT_SHADER, fragmentSource]]) {
      const shader = gl.createShader(type);
      gl.shaderSource(shader, source);
      gl.compileShader(shader);
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
        throw new Error("the " + name + " shader does not compile: " + gl.getShaderInfoLog(shader));
      }
      gl.attachShader(program, shader);
    }
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      throw new Error("the " + name + " program does not link: " + gl.getProgramInfoLog(program));
    }
    const uniforms = {};
    for (let i = 0; i < gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS); i++) {
      const name = gl.getActiveUniform(program, i).name;
      uniforms[name] = gl.getUniformLocation(program, name);
    }
    return { program, uniforms, attribute: (name) => gl.getAttribLocation(program, name) };
  }

  function vertexArray(program, buffer, layout) { // layout: [[attribute, components], ...] interleaved floats
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    const stride = layout.reduce((sum, [, n]) => sum + n, 0) * 4;
    let offset = 0;
    for (const [name, n] of layout) {
      const location = program.attribute(name);
      if (location >= 0) {
        gl.enableVertexAttribArray(location);
        gl.vertexAttribPointer(location, n, gl.FLOAT, false, stride, offset);
      }
      offset += n * 4;
    }
    return vao;
  }

  function setUp() {
    programs = {};
    for (const [name, sources] of Object.entries(JSON.parse(document.getElementById("shaders").textContent))) {
      programs[name] = compile(name, sources);
    }
    const mesh = programs.mesh;
    gl.useProgram(mesh.program);
    gl.uniform1f(mesh.uniforms.u_ambient, data.light.ambient);
    gl.uniform1f(mesh.uniforms.u_diffuse, data.light.diffuse);
    gl.uniform1f(mesh.uniforms.u_specular, data.light.specular);
    gl.uniform1f(mesh.uniforms.u_shininess, data.light.shininess);
    data.meshVaos = data.meshes.map(([vOffset, vCount, iOffset, iCount]) => {
      const buffer = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, floats(vOffset, vCount * 6), gl.STATIC_DRAW);
      const vao = vertexArray(mesh, buffer, [["in_position", 3], ["in_normal", 3]]);
      const indices = gl.createBuffer();
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(bytes.buffer, bytes.byteOffset + iOffset, iCount), gl.STATIC_DRAW);
      gl.bindVertexArray(null);
      return { vao, count: iCount };
    });
    data.gridVaos = data.grids.map(([offset, count, fade]) => {
      const buffer = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, floats(offset, count * 3), gl.STATIC_DRAW);
      const vao = vertexArray(programs.grid, buffer, [["in_position", 3]]);
      gl.bindVertexArray(null);
      return { vao, count, fade };
    });
    data.lineBuffer = gl.createBuffer();
    data.lineVao = vertexArray(programs.line, data.lineBuffer, [["in_a", 3], ["in_b", 3], ["in_corner", 2]]);
    data.quadVao = gl.createVertexArray(); // the text quads come from gl_VertexID alone
    gl.bindVertexArray(null);
    data.textures = [];
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  }

  function texture(index) { // the text mask's R8 texture, made on first use
    if (!data.textures[index]) {
      const [w, h, offset] = data.texts[index];
      const t = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, t);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.R8, w, h, 0, gl.RED, gl.UNSIGNED_BYTE, new Uint8Array(bytes.buffer, bytes.byteOffset + offset, w * h));
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      data.textures[index] = t;
    }
    return data.textures[index];
  }

  // -- drawing a frame (renderer.py's render and _render_view) ------------------------------

  function clearRect(rect, color) { // a rectangle's depth, and its colour if one is given
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(...rect);
    if (color) {
      gl.clearColor(color[0], color[1], color[2], 1.0);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    } else {
      gl.clear(gl.DEPTH_BUFFER_BIT);
    }
    gl.disable(gl.SCISSOR_TEST);
  }

  function drawFrame(layout, numbers) {
    gl.viewport(0, 0, W, H);
    gl.depthMask(true);
    clearRect([0, 0, W, H], layout.background);
    let at = 0;
    const take = (n) => numbers.subarray(at, (at += n));
    layout.views.forEach((view, n) => drawView(view, take, n === 0));
    if (layout.caption) drawCaption(layout.caption);
  }

  function drawView(view, take, fresh) {
    const [x, y, w, h] = view.rect;
    gl.viewport(x, y, w, h);
    if (view.background) clearRect(view.rect, view.background);
    else if (!fresh) clearRect(view.rect, null);
    const head = take(19); // the view matrix and the orbit pivot
    const V = orbited(head.subarray(0, 16), [...head.subarray(16, 19)]);
    const P = new Float32Array(view.projection);
    const eye = rigidEye(V);
    const light = worldFromEye(V, data.light.eye_position);
    const kinds = { mesh: [], grid: [], line: [], label: [] };
    for (const item of view.items) {
      const entry = { item };
      if (item[0] === "mesh") entry.numbers = take(16);
      else if (item[0] === "line") entry.numbers = take(3 * item[4]);
      else if (item[0] === "label") entry.numbers = take(item[6] ? 6 : 3);
      kinds[item[0]].push(entry);
    }
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    const mesh = programs.mesh;
    gl.useProgram(mesh.program);
    gl.uniformMatrix4fv(mesh.uniforms.u_view, false, V);
    gl.uniformMatrix4fv(mesh.uniforms.u_projection, false, P);
    gl.uniform3fv(mesh.uniforms.u_eye_position, eye);
    gl.uniform3fv(mesh.uniforms.u_light_position, light);
    for (const entry of kinds.mesh) if (entry.item[2][3] >= 1.0) drawMesh(entry);
    gl.disable(gl.CULL_FACE);
    for (const entry of kinds.line) if (entry.item[1][3] >= 1.0) drawLine(entry, V, P, w, h);
    gl.enable(gl.BLEND);
    gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    for (const entry of kinds.grid) drawGrid(entry, V, P);
    gl.depthMask(false);
    const distance = (entry) => {
      if (entry.item[0] === "mesh") {
        const m = entry.numbers, c = data.meshes[entry.item[1]][4];
        const centre = [0, 1, 2].map((r) => m[r] * c[0] + m[4 + r] * c[1] + m[8 + r] * c[2] + m[12 + r]);
        return Math.hypot(...sub(centre, eye));
      }
      const p = entry.numbers, n = p.length / 3, mean = [0, 0, 0];
      for (let i = 0; i < n; i++) for (let k = 0; k < 3; k++) mean[k] += p[3 * i + k] / n;
      return Math.hypot(...sub(mean, eye));
    };
    const seeThrough = kinds.mesh.filter((e) => e.item[2][3] < 1.0).concat(kinds.line.filter((e) => e.item[1][3] < 1.0));
    seeThrough.map((e) => [e, -distance(e)]).sort((a, b) => a[1] - b[1]).forEach(([entry]) => {
      if (entry.item[0] === "mesh") { drawMesh(entry); gl.disable(gl.CULL_FACE); } else drawLine(entry, V, P, w, h);
    });
    const xray = kinds.mesh.filter((e) => e.item[4] > 0).concat(kinds.line.filter((e) => e.item[3] > 0));
    if (xray.length) { // only where something nearer hides them
      gl.depthFunc(gl.GREATER);
      for (const entry of xray) {
        if (entry.item[0] === "mesh") { drawMesh(entry, entry.item[4]); gl.disable(gl.CULL_FACE); } else drawLine(entry, V, P, w, h, entry.item[3]);
      }
      gl.depthFunc(gl.LESS);
    }
    gl.depthMask(true);
    gl.disable(gl.DEPTH_TEST);
    drawLabels(kinds.label, V, P, view.rect);
    if (view.label) {
      const [text, color] = view.label;
      drawText({ text, color, align: "left" }, CAPTION_MARGIN, h - CAPTION_MARGIN, view.rect, true, false);
    }
    gl.disable(gl.BLEND);
  }

  function drawMesh(entry, alpha) {
    const [, meshIndex, color, unlit] = entry.item;
    const program = programs.mesh;
    const [normal, keepsWinding] = normalMatrix(entry.numbers);
    if (keepsWinding) gl.enable(gl.CULL_FACE); else gl.disable(gl.CULL_FACE);
    // The shader's per-instance attributes (the desktop draws a run of items in one instanced draw),
    // here constant attributes: one item a draw.  A matrix takes one location a column.
    const at = program.instance || (program.instance = {
      model: program.attribute("i_model"), normal: program.attribute("i_normal_matrix"),
      color: program.attribute("i_color"), unlit: program.attribute("i_unlit"),
    });
    for (let c = 0; c < 4; c++) gl.vertexAttrib4fv(at.model + c, entry.numbers.subarray(4 * c, 4 * c + 4));
    for (let c = 0; c < 3; c++) gl.vertexAttrib3fv(at.normal + c, normal.subarray(3 * c, 3 * c + 3));
    gl.vertexAttrib4f(at.color, color[0], color[1], color[2], alpha === undefined ? color[3] : alpha);
    gl.vertexAttrib1f(at.unlit, unlit);
    const { vao, count } = data.meshVaos[meshIndex];
    gl.bindVertexArray(vao);
    gl.drawElements(gl.TRIANGLES, count, gl.UNSIGNED_INT, 0);
    gl.bindVertexArray(null);
  }

  function drawGrid(entry, V, P) {
    const [, gridIndex, color] = entry.item;
    const program = programs.grid, grid = data.gridVaos[gridIndex];
    gl.useProgram(program.program);
    gl.uniformMatrix4fv(program.uniforms.u_view, false, V);
    gl.uniformMatrix4fv(program.uniforms.u_projection, false, P);
    gl.uniform4fv(program.uniforms.u_color, color);
    gl.uniform1f(program.uniforms.u_fade_radius, grid.fade);
    gl.bindVertexArray(grid.vao);
    gl.drawArrays(gl.LINES, 0, grid.count);
    gl.bindVertexArray(null);
    gl.useProgram(programs.mesh.program);
  }

  const CORNERS = [[0, -1], [0, 1], [1, -1], [0, 1], [1, -1], [1, 1]]; // polyline.geom's strip as two triangles

  function drawLine(entry, V, P, w, h, alpha) {
    const [, color, width] = entry.item;
    const p = entry.numbers, segments = p.length / 3 - 1;
    if (segments < 1) return;
    const vertices = new Float32Array(segments * 6 * 8);
    let k = 0;
    for (let s = 0; s < segments; s++) {
      for (const [end, side] of CORNERS) {
        for (let i = 0; i < 6; i++) vertices[k++] = p[3 * s + i];
        vertices[k++] = end; vertices[k++] = side;
      }
    }
    const program = programs.line;
    gl.useProgram(program.program);
    gl.bindBuffer(gl.ARRAY_BUFFER, data.lineBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, vertices, gl.DYNAMIC_DRAW);
    gl.uniformMatrix4fv(program.uniforms.u_view, false, V);
    gl.uniformMatrix4fv(program.uniforms.u_projection, false, P);
    gl.uniform2f(program.uniforms.u_viewport_size, w, h);
    gl.uniform1f(program.uniforms.u_width, width);
    gl.uniform4f(program.uniforms.u_color, color[0], color[1], color[2], alpha === undefined ? color[3] : alpha);
    gl.bindVertexArray(data.lineVao);
    gl.drawArrays(gl.TRIANGLES, 0, segments * 6);
    gl.bindVertexArray(null);
    gl.useProgram(programs.mesh.program);
  }

  function drawLabels(labels, V, P, rect) { // renderer._draw_labels: each at its point's pixel, unless behind
    const [, , w, h] = rect;
    const PV = multiply(P, V);
    for (const { item, numbers } of labels) {
      const [, text, color, offset, align, background, away] = item;
      let [px, py, inFront] = project(PV, numbers, w, h);
      if (!inFront) continue;
      const label = { text, color, align, background };
      if (away) [px, py] = beyond(label, [px, py], project(PV, numbers.subarray(3), w, h));
      const inside = px >= 0 && px <= w && py >= 0 && py <= h;
      drawText(label, px + offset[0], h - (py + offset[1]), rect, false, inside);
    }
  }

  function beyond(label, anchor, start) { // renderer._beyond: the box just past the anchor, seen from start
    const dx = anchor[0] - start[0], dy = anchor[1] - start[1], length = Math.hypot(dx, dy);
    if (length < 1e-6) return anchor;
    const ux = dx / length, uy = dy / length;
    const [tw, th] = data.texts[label.text];
    const halfW = tw / 2 + Math.max(2, Math.trunc(th * 0.15)), halfH = th / 2 + 2;
    const reach = Math.min(ux ? halfW / Math.abs(ux) : Infinity, uy ? halfH / Math.abs(uy) : Infinity) + 3.0;
    const shift = { left: -tw / 2, center: 0, right: tw / 2 }[label.align];
    return [anchor[0] + reach * ux + shift, anchor[1] + reach * uy];
  }

  function roundHalfEven(v) { // Python's round()
    const r = Math.round(v);
    return Math.abs(v % 1) === 0.5 && r % 2 !== 0 ? r - 1 : r;
  }

  function drawText(label, anchorX, anchorY, rect, fromTop, keepInside) { // renderer._draw_text
    const [x, y, w, h] = rect;
    const [tw, th] = data.texts[label.text];
    const shift = { left: 0, center: tw / 2, right: tw }[label.align];
    const rise = fromTop ? th : th / 2;
    let left = roundHalfEven(anchorX - shift), bottom = roundHalfEven(anchorY - rise);
    const pad = Math.max(2, Math.trunc(th * 0.15));
    if (keepInside) {
      left = Math.min(Math.max(left, pad), Math.max(pad, w - tw - pad));
      bottom = Math.min(Math.max(bottom, pad), Math.max(pad, h - th - pad));
    }
    const program = programs.text;
    gl.useProgram(program.program);
    gl.viewport(x, y, w, h);
    gl.uniform2f(program.uniforms.u_viewport_size, w, h);
    gl.uniform2f(program.uniforms.u_viewport_origin, x, y);
    if (label.background) {
      gl.uniform4f(program.uniforms.u_rect, left - pad, bottom - Math.floor(pad / 2), left + tw + pad, bottom + th + Math.floor(pad / 2));
      gl.uniform4fv(program.uniforms.u_box_color, label.background);
    } else {
      gl.uniform4f(program.uniforms.u_rect, left, bottom, left + tw, bottom + th);
      gl.uniform4f(program.uniforms.u_box_color, 0, 0, 0, 0);
    }
    gl.uniform4f(program.uniforms.u_text_rect, left, bottom, left + tw, bottom + th);
    gl.uniform4fv(program.uniforms.u_color, label.color);
    gl.uniform1i(program.uniforms.u_use_mask, 1);
    gl.uniform1i(program.uniforms.u_mask, 0);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, texture(label.text));
    gl.bindVertexArray(data.quadVao);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    gl.bindVertexArray(null);
    gl.useProgram(programs.mesh.program);
  }

  function drawCaption(caption) { // renderer._draw_caption: the band, then its lines from the top down
    gl.viewport(0, 0, W, H);
    gl.disable(gl.DEPTH_TEST);
    gl.enable(gl.BLEND);
    gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    const program = programs.text;
    gl.useProgram(program.program);
    gl.uniform2f(program.uniforms.u_viewport_size, W, H);
    gl.uniform2f(program.uniforms.u_viewport_origin, 0, 0);
    gl.uniform4f(program.uniforms.u_rect, 0, 0, W, caption.band);
    gl.uniform4fv(program.uniforms.u_box_color, caption.background);
    gl.uniform1i(program.uniforms.u_use_mask, 0);
    gl.bindVertexArray(data.quadVao);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    gl.bindVertexArray(null);
    for (const [text, color, x, top, align] of caption.lines) {
      drawText({ text, color, align }, x, top, [0, 0, W, H], true, false);
    }
    gl.disable(gl.BLEND);
  }

  // -- the clock -------------------------------------------------------------------------

  function currentFrame(step) {
    const frames = step.frames.length;
    const times = step.times, last = times[frames - 1];
    if (frames === 1) return 0;
    if (hash.t === "still") return step.snapshot; // the moment of the step's still picture
    if (hash.t !== null) { // the frame nearest that moment
      let best = 0;
      for (let k = 1; k < frames; k++) if (Math.abs(times[k] - hash.t) < Math.abs(times[best] - hash.t)) best = k;
      return best;
    }
    let t = (performance.now() - stepStart) / 1000.0;
    if (step.loops) t %= last + (last - times[frames - 2]); // one frame's time after the last, the first again
    let k = 0;
    while (k + 1 < frames && times[k + 1] <= t) k++;
    return k;
  }

  function tick() {
    const step = data.steps[page.step];
    const frame = currentFrame(step);
    if (dirty || frame !== page.frame) {
      dirty = false;
      page.frame = frame;
      page.frames = step.frames.length;
      const [layout, offset] = step.frames[frame];
      drawFrame(data.layouts[layout], floats(offset, countNumbers(data.layouts[layout])));
      page.draws += 1;
      if (page.firstFrameMs === null) {
        page.firstFrameMs = performance.now();
        page.ready = true;
      }
    }
    requestAnimationFrame(tick);
  }

  function countNumbers(layout) { // how many numbers a frame of this layout has
    if (layout.count === undefined) {
      let n = 0;
      for (const view of layout.views) {
        n += 19;
        for (const item of view.items) {
          n += item[0] === "mesh" ? 16 : item[0] === "line" ? 3 * item[4] : item[0] === "label" ? (item[6] ? 6 : 3) : 0;
        }
      }
      layout.count = n;
    }
    return layout.count;
  }

  // -- input -----------------------------------------------------------------------------

  function listen() {
    const buttons = { previous: () => page.step - 1, next: () => page.step + 1, replay: () => page.step };
    for (const [id, where] of Object.entries(buttons)) {
      const button = document.getElementById(id);
      // no focus kept: space then steps once (the key), not twice (the key and the button)
      button.addEventListener("click", () => { show(where()); button.blur(); });
    }
    document.addEventListener("keydown", (event) => {
      if (event.altKey || event.ctrlKey || event.metaKey) return;
      const moves = { ArrowRight: 1, PageDown: 1, " ": 1, ArrowLeft: -1, PageUp: -1 };
      if (event.key in moves) show(page.step + moves[event.key]);
      else if (event.key === "Home" || event.key === "r") show(page.step); // as the window's Home: again
      else return;
      event.preventDefault();
    });
    addEventListener("hashchange", () => { // an edited address: the page follows it
      const before = hash;
      hash = readHash();
      if (hash.webgl !== before.webgl) return location.reload();
      fit();
      show(hash.step !== null ? hash.step - 1 : page.step);
    });
    addEventListener("resize", fit);
    // One pointer (mouse or finger) orbits; a horizontal swipe of two fingers, or of one on the bar above, steps.
    const pointers = new Map();
    let swipe = null;
    const swiped = (dx, dy) => { if (Math.abs(dx) > SWIPE_PIXELS && Math.abs(dx) > 2 * Math.abs(dy)) show(page.step + (dx < 0 ? 1 : -1)); };
    for (const element of [canvas, still]) {
      element.addEventListener("pointerdown", (event) => {
        element.setPointerCapture(event.pointerId);
        pointers.set(event.pointerId, [event.clientX, event.clientY]);
        if (pointers.size === 2) swipe = [...pointers.values()].reduce((a, p) => [a[0] + p[0] / 2, a[1] + p[1] / 2], [0, 0]);
        event.preventDefault();
      });
      element.addEventListener("pointermove", (event) => {
        const last = pointers.get(event.pointerId);
        if (!last) return;
        pointers.set(event.pointerId, [event.clientX, event.clientY]);
        if (pointers.size !== 1 || !page.webgl) return;
        drag(event.clientX - last[0], event.clientY - last[1]);
      });
      const up = (event) => {
        if (pointers.size === 2 && swipe) {
          const mid = [...pointers.values()].reduce((a, p) => [a[0] + p[0] / 2, a[1] + p[1] / 2], [0, 0]);
          swiped(mid[0] - swipe[0], mid[1] - swipe[1]);
          swipe = null;
        }
        pointers.delete(event.pointerId);
      };
      element.addEventListener("pointerup", up);
      element.addEventListener("pointercancel", up);
    }
    const bar = document.querySelector("header");
    let start = null;
    bar.addEventListener("touchstart", (event) => { start = [event.touches[0].clientX, event.touches[0].clientY]; }, { passive: true });
    bar.addEventListener("touchend", (event) => {
      if (start && event.changedTouches.length) swiped(event.changedTouches[0].clientX - start[0], event.changedTouches[0].clientY - start[1]);
      start = null;
    });
  }

  function drag(dx, dy) { // viewer/orbit.py's orbit: drag right turns the scene right
    const step = data.steps[page.step];
    const [layout, offset] = step.frames[page.frame];
    const view = data.layouts[layout].views[0];
    let elevation = 0.0;
    if (view) {
      const numbers = floats(offset, 19);
      elevation = hash.elevation !== null ? hash.elevation : angles(numbers.subarray(0, 16), [...numbers.subarray(16, 19)])[1];
    }
    orbit.az -= ORBIT_DEG_PER_PIXEL * dx;
    const el = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, elevation + orbit.el + ORBIT_DEG_PER_PIXEL * dy));
    orbit.el = el - elevation;
    dirty = true;
  }

  // -- start -----------------------------------------------------------------------------

  async function start() {
    page.step = -1;
    show(hash.step !== null ? hash.step - 1 : 0);
    fit();
    listen();
    if (!hash.webgl) return fallback("WebGL2 is turned off on this page (#webgl=0).");
    if (typeof DecompressionStream === "undefined") return fallback("This browser cannot unpack the page's scenes (no DecompressionStream).");
    gl = canvas.getContext("webgl2", { antialias: true, alpha: false, preserveDrawingBuffer: true });
    if (!gl) return fallback("This browser gives the page no WebGL2 (it is off, or the graphics driver is not supported).");
    try {
      const unpacked = await inflate(document.getElementById("lesson-data").textContent);
      const length = new DataView(unpacked.buffer).getUint32(0, true);
      data = JSON.parse(new TextDecoder().decode(unpacked.subarray(4, 4 + length)));
      bytes = unpacked.subarray(4 + length);
      setUp();
    } catch (error) {
      return fallback("The 3D view failed (" + error.message + ").");
    }
    page.webgl = true;
    statusLine.textContent = (statusLine.textContent ? statusLine.textContent + "  " : "") +
      "Drag to turn the view; arrow keys, page up/down, space, the buttons or a two-finger swipe move through the steps.";
    fit(); // the status line may have grown
    requestAnimationFrame(tick);
  }

  start();
})();
