// The report's animated fleet map: deck.gl (inlined, gzip+base64) drawing the run's net
// as the base layer and the fleet's FCD traces as a trips layer coloured by fleet state.
// No network access: deck.gl is decompressed in the page and loaded from a blob URL.
(function () {
  "use strict";
  const status = document.getElementById("fleetmap-status");
  function fail(msg) {
    status.textContent = msg;
  }
  async function loadDeck() {
    const b64 = document.getElementById("deckgl-gz").textContent.trim();
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
    const text = await new Response(stream).text();
    const url = URL.createObjectURL(new Blob([text], { type: "text/javascript" }));
    await new Promise((resolve, reject) => {
      const s = document.createElement("script");
      s.src = url;
      s.onload = resolve;
      s.onerror = () => reject(new Error("deck.gl did not load"));
      document.head.appendChild(s);
    });
  }
  function fmtTime(sec) {
    const s = Math.max(0, Math.floor(sec));
    const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), r = s % 60;
    return String(h).padStart(2, "0") + ":" + String(m).padStart(2, "0") + ":" + String(r).padStart(2, "0");
  }
  async function main() {
    const D = JSON.parse(document.getElementById("fleetmap-data").textContent);
    if (typeof DecompressionStream === "undefined") {
      fail("This browser cannot decompress the inlined map library (DecompressionStream); use a current browser.");
      return;
    }
    await loadDeck();
    const el = document.getElementById("fleetmap");
    const width = el.clientWidth, height = el.clientHeight;
    const [x0, y0, x1, y1] = D.bounds;
    let views, viewState;
    if (D.geo) {
      views = new deck.MapView({ repeat: false });
      const vp = new deck.WebMercatorViewport({ width, height }).fitBounds([[x0, y0], [x1, y1]], { padding: 20 });
      viewState = { longitude: vp.longitude, latitude: vp.latitude, zoom: vp.zoom, pitch: 0, bearing: 0 };
    } else {
      views = new deck.OrthographicView({ flipY: false });
      const zoom = Math.log2(Math.min(width / Math.max(x1 - x0, 1), height / Math.max(y1 - y0, 1)) * 0.95);
      viewState = { target: [(x0 + x1) / 2, (y0 + y1) / 2, 0], zoom: zoom, minZoom: zoom - 3, maxZoom: zoom + 8 };
    }
    const coord = D.geo ? deck.COORDINATE_SYSTEM.LNGLAT : deck.COORDINATE_SYSTEM.CARTESIAN;
    const kmax = Math.max(1e-9, ...D.net.map((d) => d.k));
    // the net as straight segments: a LineLayer costs far less per frame than a PathLayer
    // (which matters on software WebGL, e.g. a VM without GPU)
    const segs = [];
    for (const d of D.net) for (let i = 1; i < d.p.length; i++) segs.push({ a: d.p[i - 1], b: d.p[i], k: d.k });
    const netLayer = new deck.LineLayer({
      id: "net",
      data: segs,
      coordinateSystem: coord,
      getSourcePosition: (d) => d.a,
      getTargetPosition: (d) => d.b,
      getColor: (d) => (d.k > 0 ? [120, 120, 120, 80 + Math.round(140 * Math.sqrt(d.k / kmax))] : [200, 200, 200, 255]),
      getWidth: (d) => 1 + 2 * Math.sqrt(d.k / kmax),
      widthUnits: "pixels",
    });
    const colors = D.states.map((s) => s.rgb);
    const labels = D.states.map((s) => s.label);
    function firstAtLeast(ts, x) {
      let lo = 0, hi = ts.length;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (ts[mid] < x) lo = mid + 1;
        else hi = mid;
      }
      return lo;
    }
    // the part of each trace inside the trail window: the trips layer then handles a few
    // points per vehicle per frame instead of the whole day
    function windowed(time, trail) {
      const out = [];
      for (const d of D.trips) {
        const ts = d.t;
        if (time < ts[0] || time - trail > ts[ts.length - 1]) continue;
        const lo = Math.max(0, firstAtLeast(ts, time - trail) - 1);
        const hi = Math.min(ts.length, firstAtLeast(ts, time) + 1);
        if (hi - lo >= 2) out.push({ p: d.p.slice(lo, hi), t: ts.slice(lo, hi), s: d.s.slice(lo, hi) });
      }
      return out;
    }
    // each drawn vehicle's position at time t, interpolated between its FCD samples
    function heads(time) {
      const out = [];
      for (const d of D.trips) {
        const ts = d.t;
        const n = ts.length;
        if (time < ts[0] || time > ts[n - 1]) continue;
        let lo = 0, hi = n - 1;
        while (hi - lo > 1) {
          const mid = (lo + hi) >> 1;
          if (ts[mid] <= time) lo = mid;
          else hi = mid;
        }
        const f = ts[hi] > ts[lo] ? (time - ts[lo]) / (ts[hi] - ts[lo]) : 0;
        const a = d.p[lo], b = d.p[hi];
        out.push({ id: d.id, s: d.s[lo], p: [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])] });
      }
      return out;
    }
    let t = 0, playing = true, last = performance.now();
    const slider = document.getElementById("fleetmap-time");
    const clock = document.getElementById("fleetmap-clock");
    const button = document.getElementById("fleetmap-play");
    const speedSel = document.getElementById("fleetmap-speed");
    slider.max = String(D.duration);
    // accessors defined once: a new function each frame would make deck.gl rebuild buffers
    const tripPath = (d) => d.p;
    const tripTimes = (d) => d.t;
    const tripColors = (d) => d.s.map((s) => colors[s]);
    const headPos = (d) => d.p;
    const headColor = (d) => colors[d.s];
    function layers() {
      const trail = Math.max(D.trail, 5 * Number(speedSel.value));
      return [
        netLayer,
        new deck.TripsLayer({
          id: "fleet",
          data: windowed(t, trail),
          coordinateSystem: coord,
          getPath: tripPath,
          getTimestamps: tripTimes,
          getColor: tripColors,
          currentTime: t,
          trailLength: trail,
          fadeTrail: true,
          capRounded: true,
          jointRounded: true,
          getWidth: 4,
          widthUnits: "pixels",
          widthMinPixels: 3,
        }),
        new deck.ScatterplotLayer({
          id: "vehicles",
          data: heads(t),
          coordinateSystem: coord,
          getPosition: headPos,
          getFillColor: headColor,
          getLineColor: [40, 40, 40],
          stroked: true,
          radiusUnits: "pixels",
          getRadius: 4,
          lineWidthUnits: "pixels",
          getLineWidth: 1,
          pickable: true,
        }),
      ];
    }
    const map = new deck.Deck({
      parent: el,
      views: views,
      initialViewState: viewState,
      controller: true,
      layers: layers(),
      getTooltip: ({ object }) => (object && object.id ? object.id + ": " + labels[object.s] : null),
    });
    window.fleetmapDeck = map;
    window.fleetmapFrames = 0;
    function frame(now) {
      window.fleetmapFrames++;
      const dt = Math.min((now - last) / 1000, 0.25);
      last = now;
      if (playing) {
        t += dt * Number(speedSel.value);
        if (t > D.duration) t = 0;
        slider.value = String(t);
      }
      clock.textContent = fmtTime(D.start + t);
      map.setProps({ layers: layers() });
      requestAnimationFrame(frame);
    }
    slider.addEventListener("input", () => {
      t = Number(slider.value);
    });
    button.addEventListener("click", () => {
      playing = !playing;
      button.textContent = playing ? "pause" : "play";
    });
    status.textContent = "";
    window.fleetmapReady = true;
    requestAnimationFrame(frame);
  }
  main().catch((err) => {
    fail("The animated map could not be drawn: " + err.message);
    console.error(err);
  });
})();
