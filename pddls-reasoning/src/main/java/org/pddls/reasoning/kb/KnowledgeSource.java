package org.pddls.reasoning.kb;

import java.nio.file.Path;
import java.util.Objects;

/**
 * One document of a knowledge base: a file the caller added, or an ontology loaded for an {@code
 * owl:imports}.
 *
 * @param name how diagnostics and provenance name it: the file as given, or the import's IRI when fetched
 * @param file the local file read, or null when fetched from an allowed remote prefix
 * @param format the syntax it was read in
 * @param importedAs the IRI of the {@code owl:imports} that brought it in, or {@code ""} for a file added
 *     by the caller
 * @param triples how many triples it asserts
 */
public record KnowledgeSource(
    String name, Path file, KnowledgeFormat format, String importedAs, long triples) {

  public KnowledgeSource {
    Objects.requireNonNull(name, "name");
    Objects.requireNonNull(format, "format");
    importedAs = Objects.requireNonNullElse(importedAs, "");
  }

  public boolean imported() {
    return !importedAs.isEmpty();
  }
}
