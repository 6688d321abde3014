# Builds the static viewer and publishes it to GitHub Pages on every push to main.
name: pages
on:
  push:
    branches: [main]
  workflow_dispatch:
permissions:
  contents: read
  pages: write
  id-token: write
concurrency:
  group: pages
  cancel-in-progress: true
jobs:
  build:
    runs-on: ubuntu-24.04
    # Debian 12, the system scripts/bootstrap.sh sets up: it installs the packages the site needs
    # (its one list; it runs apt-get itself, as root here), runs npm install and builds the wasm.
    container: debian:bookworm
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
      - name: Set up and build the wasm reader (scripts/bootstrap.sh --site)
        run: bash scripts/bootstrap.sh --site
      - name: Build the site
        run: npx vite build
      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist
  deploy:
    needs: build
    runs-on: ubuntu-24.04
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
