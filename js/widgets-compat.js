
/* gbcore: copied to _static/widgets/compat.js by `make vendor`; runs before the widget renderer
   (embed.js, the standalone bundle of @jupyter-widgets/html-manager 1.0.15) on pages that hold widget state.
   1. Where the renderer is loaded as an AMD module instead (embed-amd.js under require.js), it loads its
      icon fonts from the folder of that module, which require.js would resolve against the page's own
      folder (a 404 per font): point that module at the folder these scripts are served from
      (_static/widgets/), whatever the depth of the page.  With embed.js there is no require and this
      step does nothing.
   2. The renderer typesets widget labels with the MathJax 2 call MathJax.Hub.Queue(["Typeset", ...]);
      the book loads MathJax 3, which has no Hub (a TypeError per label): map that call onto
      MathJax 3's typesetPromise, before and after MathJax 3 replaces window.MathJax at start-up. */
(function () {
  var src = document.currentScript && document.currentScript.src;
  if (src && typeof require !== "undefined") {
    require.config({ paths: { "@jupyter-widgets/html-manager/dist": src.slice(0, src.lastIndexOf("/")) } });
  }
  var hub = {
    Queue: function () {
      for (var i = 0; i < arguments.length; i++) {
        var a = arguments[i];
        if (Array.isArray(a) && a[0] === "Typeset" && window.MathJax && window.MathJax.typesetPromise) {
          window.MathJax.typesetPromise(a[2] ? [a[2]] : undefined).catch(function () {});
        }
      }
    }
  };
  var mj = window.MathJax = window.MathJax || {};
  if (mj.version) { if (!mj.Hub) { mj.Hub = hub; } return; }   /* MathJax 3 already started */
  mj.Hub = hub;
  mj.startup = mj.startup || {};
  var ready = mj.startup.ready;
  mj.startup.ready = function () {
    if (ready) { ready(); } else { window.MathJax.startup.defaultReady(); }
    window.MathJax.Hub = hub;
  };
})();
