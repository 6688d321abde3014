// CSV in the browser tests: the fields of one line of the viewer's exports, by the Vitest tests'
// RFC 4180 parser (tests/web/helpers.js).
import { parseCsv } from '../web/helpers.js';

export const fields = (line) => parseCsv(line)[0] ?? [''];
