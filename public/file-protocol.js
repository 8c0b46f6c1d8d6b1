// Opened from disk (file://), the app's module script cannot load: say how to serve it instead. A classic script,
// because module scripts are exactly what file:// pages may not load.
if (location.protocol === 'file:') {
  var notice = document.getElementById('served-over-http');
  if (notice) notice.hidden = false;
  // The page's stylesheet does not load from file:// either: the rest of the page would show unstyled and dead.
  var page = document.getElementById('page');
  if (page) page.hidden = true;
}
