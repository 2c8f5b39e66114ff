package org.pddls.repository;

/**
 * One domain version of the repository.
 *
 * @param graph the IRI of the named graph holding its RDF and its text
 * @param name the domain's name
 * @param iri the IRI its context binds the domain to, or null
 * @param publisher the publisher's IRI
 * @param version 1, then one more each time the same name and publisher is added with other content
 * @param fileName the name of the file it was added from (export writes it back under this name)
 * @param sha256 the SHA-256 of its text, hex
 * @param skills how many actions it has
 */
public record DomainEntry(String graph, String name, String iri, String publisher, int version, String fileName,
    String sha256, int skills) {}
