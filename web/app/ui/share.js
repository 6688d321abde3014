// Copy link: copies the address of the current view (state/link/) and says whether it could.
import { copyText } from './clipboard.js';

export function installShare(button, { urlState, toast }) {
  button.addEventListener('click', async () => {
    const ok = await copyText(urlState.link);
    toast.show(ok ? 'Link copied' : 'Could not copy: the link is in the address bar');
  });
}
