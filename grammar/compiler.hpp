#pragma once
// Semantic checks and lowering of parsed grammars into the IR of a Library (internal).
#include "grammar/ast.hpp"
#include "grammar/library.hpp"

namespace polis::grammar {

// Appends the file's grammars and terminals to `library`; grammars with errors are dropped.
void lowerFile(const ast::File& file, DiagnosticSink& sink, const CompileOptions& options, Library& library);

}  // namespace polis::grammar
