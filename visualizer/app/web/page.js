// The page's side of ShadeLab in the browser: the Module the program starts with, the
// loading status, and window.shadelab for the page's tests and measurements (docs/web.md):
//   shadelab.firstFrame   a promise of the first frame's times (ms since navigation): at_ms,
//                         drawn; main_ms, the program started; fonts_ms, its font atlas
//   shadelab.dump()       a promise of the next frame's text and widgets (JSON, app_web.cpp)
//   shadelab.bench        a promise of the frame times of ?bench=N
"use strict";
(function () {
  const status = document.getElementById("status");
  const waiting = {};  // event name → resolvers
  const wait = (name) => new Promise((resolve) => (waiting[name] = waiting[name] || []).push(resolve));
  const api = {
    firstFrame: wait("first-frame").then((f) => Object.assign(f, { at_ms: performance.now() })),
    bench: wait("bench"),
    errors: [],
    dump() {
      const p = wait("dump");
      Module._shadelab_request_dump();
      return p;
    },
  };
  window.shadelab = api;
  window.Module = {
    canvas: document.getElementById("canvas"),
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    setStatus: (text) => { if (text) status.textContent = text; },
    shadelabEvent(name, json) {
      if (name === "first-frame") status.style.display = "none";
      if (name === "error") api.errors.push(json);
      const list = waiting[name] || [];
      waiting[name] = [];
      const value = JSON.parse(json);
      list.forEach((resolve) => resolve(value));
    },
    onAbort(what) {
      status.style.display = "";
      status.textContent = "ShadeLab stopped: " + what;
      console.error("ShadeLab stopped: " + what);
    },
  };
  document.getElementById("canvas").focus();
})();
