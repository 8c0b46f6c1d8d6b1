/** Entry of dist/arcball-viewer.js: defines <arcball-viewer> (once, even if the script is loaded twice). */

import { ArcballViewer } from './arcballViewer';

if (!customElements.get('arcball-viewer')) customElements.define('arcball-viewer', ArcballViewer);

export { ArcballViewer };
