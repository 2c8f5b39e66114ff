package org.pddls.repository;

/**
 * One knowledge file of the repository (an ontology, conditional-predicate rules), in a named graph of its own.
 *
 * @param graph the IRI of its named graph
 * @param fileName the name of the file it was added from
 * @param publisher the publisher's IRI
 * @param sha256 the SHA-256 of the file as added, hex
 * @param triples how many triples it holds
 */
public record KnowledgeEntry(String graph, String fileName, String publisher, String sha256, long triples) {}
