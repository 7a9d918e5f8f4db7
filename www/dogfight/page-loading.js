// @ts-check
// The page's first module, tiny on purpose: it shows the playground's markup while
// app.js's modules and the engine are still on their way (index.html runs it first).

import { showLoading } from './loading.js';
import { byId } from '../shared/dom.js';

/** The page's loading view (app.js replaces it with the playground). */
export const loading = showLoading(byId(document, 'playground'));
