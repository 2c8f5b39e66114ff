package org.pddls.reasoning.kb.internal;

import java.nio.file.Path;
import org.pddls.reasoning.kb.KnowledgeFormat;

/**
 * One document to read: its bytes, how to name it, its base IRI, and the format if known (null: by
 * extension, then content).
 *
 * @param file the local file, or null for text given in code or fetched
 * @param importedAs the {@code owl:imports} IRI that asked for it, or {@code ""}
 */
public record DocumentInput(
    String name, Path file, byte[] content, KnowledgeFormat format, String base, String importedAs) {}
