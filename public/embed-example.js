// The example course page's own script (a file, so the page works under a strict script-src CSP): thirty elements,
// and a readout of the panel element's rotation from its rotationchange events.
const grid = document.getElementById('thirty');
for (let i = 0; i < 30; i++) {
  const angle = (i * 12 * Math.PI) / 180;
  const s = Math.sin(angle / 2) / Math.SQRT2;
  const figure = document.createElement('figure');
  const viewer = document.createElement('arcball-viewer');
  viewer.setAttribute('quaternion', [Math.cos(angle / 2), s, s, 0].join(','));
  const caption = document.createElement('figcaption');
  caption.textContent = `${i * 12}° about (1, 1, 0)`;
  figure.append(viewer, caption);
  grid.append(figure);
}
const readout = document.getElementById('readout');
document.getElementById('with-panel').addEventListener('rotationchange', (event) => {
  readout.textContent = event.detail.quaternion.map((v) => v.toFixed(4)).join(', ');
});
