document.body.textContent = 'ricciquad serve: the editor page is not written yet; the JSON API under /api/ works.';
