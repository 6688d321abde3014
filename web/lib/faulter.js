// The Worker that takes page faults ahead of the parse (see prefault.js). In: { port }, a
// MessagePort to the parsing Worker, once per parse.
import { serveFaults } from './prefault.js';

self.addEventListener('message', (event) => {
  if (event.data && event.data.port) serveFaults(event.data.port);
});
