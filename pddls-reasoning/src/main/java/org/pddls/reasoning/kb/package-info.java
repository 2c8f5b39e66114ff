/**
 * Knowledge bases: ontologies and data read from Turtle, N-Triples, RDF/XML, JSON-LD, OWL functional
 * syntax, Manchester syntax and OWL/XML into one Jena graph, with the document each triple came from.
 *
 * <p>Entry point: {@link org.pddls.reasoning.kb.KnowledgeBase#builder()}. Safety by default: {@code
 * owl:imports} resolve only through a catalog ({@code catalog-v001.xml}) or import folders given in {@link
 * org.pddls.reasoning.kb.KnowledgeSettings}; nothing is fetched unless a prefix is allowed; JSON-LD contexts
 * load through pddls-jena's deny-by-default loader; XML documents with an external DTD, external or
 * parameter entities are refused before parsing, and entity expansion is bounded (JDK limit for RDF/XML,
 * the OWL API's for OWL/XML). Errors are reported as diagnostics (file, line, column) and end in a {@link
 * org.pddls.reasoning.kb.KnowledgeException}.
 */
package org.pddls.reasoning.kb;
