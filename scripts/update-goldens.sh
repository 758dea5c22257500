#!/usr/bin/env bash
# Re-renders every golden image in tests/golden/ from the current code, and rewrites the facade
# grammar goldens (tests/data/grammar/{valid,invalid}/*.expected diagnostics and
# tests/data/grammar/glsl/*.glsl). Review the changes (git diff --stat, and look at them)
# before committing: goldens change only on purpose. `--grammar-only` skips the images.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh ci test_grammar_parser_golden_test test_grammar_codegen_test
POLIS_UPDATE_GOLDENS=1 build/ci/tests/test_grammar_parser_golden_test --gtest_filter='ParserGolden.*'
POLIS_UPDATE_GOLDENS=1 build/ci/tests/test_grammar_codegen_test --gtest_filter='Codegen.SmallGrammarMatchesGolden'
git status --short tests/data/grammar
if [[ "${1:-}" == "--grammar-only" ]]; then exit 0; fi
scripts/build.sh ci test_image_render
POLIS_UPDATE_GOLDENS=1 POLIS_VALIDATE=1 build/ci/tests/image/test_image_render "$@"
git status --short tests/golden
