import { mountArcball } from './app';
import { createRotationStore } from './store';
import styles from './ui/styles.css?inline';

const style = document.createElement('style');
style.textContent = styles;
document.head.append(style);

const store = createRotationStore();
mountArcball(store, {
  viewRoot: document.querySelector<HTMLElement>('#view')!,
  panelRoot: document.querySelector<HTMLElement>('#panel')!,
});
