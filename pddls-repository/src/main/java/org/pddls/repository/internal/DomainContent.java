package org.pddls.repository.internal;

import java.util.List;
import org.apache.jena.graph.Node;
import org.pddls.core.model.Domain;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.rdf.PddlRdf;
import org.pddls.repository.DomainEntry;

/**
 * One domain version as the content model holds it: its named graph (the RDF {@code pddls convert --to
 * turtle} gives, with its text and the text's SHA-256 on the graph's own IRI), and its catalog record with one
 * entry per action.
 */
public final class DomainContent {

  private static final PddlRdf RDF = PddlRdf.create();

  private DomainContent() {}

  public static DomainEntry write(ContentWrites writes, Domain domain, LinkedNames names, String text, String sha,
      String fileName, String publisher, int version) {
    Node g = RepoVocabulary.domainGraph(sha);
    RDF.writeTriples(domain, t -> writes.insert(g, t));
    writes.insert(g, g, RepoVocabulary.SOURCE_TEXT, ContentWrites.literal(text));
    writes.insert(g, g, RepoVocabulary.SHA256, ContentWrites.literal(sha));

    DomainAnalysis analysis = new DomainAnalysis(domain, names);
    Node pub = RepoVocabulary.uri(publisher);
    writes.catalog(g, ContentWrites.type(), RepoVocabulary.DOMAIN_VERSION);
    writes.catalog(g, RepoVocabulary.DOMAIN_NAME, ContentWrites.literal(domain.name()));
    if (analysis.domainIri() != null) {
      writes.catalog(g, RepoVocabulary.DOMAIN_IRI, RepoVocabulary.uri(analysis.domainIri()));
    }
    writes.catalog(g, RepoVocabulary.PUBLISHER, pub);
    writes.catalog(g, RepoVocabulary.VERSION, ContentWrites.integer(version));
    writes.catalog(g, RepoVocabulary.FILE_NAME, ContentWrites.literal(fileName));
    writes.catalog(g, RepoVocabulary.SHA256, ContentWrites.literal(sha));
    domain.requirements().forEach(r -> writes.catalog(g, RepoVocabulary.REQUIREMENT, ContentWrites.literal(r)));
    analysis.constantTypes().forEach(t -> writes.catalog(g, RepoVocabulary.CONSTANT_TYPE, RepoVocabulary.uri(t)));
    int i = 0;
    for (DomainAnalysis.Subtype st : analysis.subtypes()) {
      Node s = RepoVocabulary.uri(RepoVocabulary.BASE + "subtype:" + sha + "/" + i++);
      writes.catalog(s, RepoVocabulary.IN_DOMAIN, g);
      writes.catalog(s, RepoVocabulary.TYPE_IRI, RepoVocabulary.uri(st.type()));
      writes.catalog(s, RepoVocabulary.SUBTYPE_OF, RepoVocabulary.uri(st.supertype()));
    }
    List<DomainAnalysis.Skill> skills = analysis.skills();
    for (DomainAnalysis.Skill skill : skills) {
      Node e = RepoVocabulary.skillEntry(sha, skill.name());
      writes.catalog(e, ContentWrites.type(), RepoVocabulary.SKILL);
      writes.catalog(e, RepoVocabulary.SKILL_IRI, RepoVocabulary.uri(skill.iri()));
      writes.catalog(e, RepoVocabulary.SKILL_NAME, ContentWrites.literal(skill.name()));
      writes.catalog(e, RepoVocabulary.IN_DOMAIN, g);
      writes.catalog(e, RepoVocabulary.PUBLISHER, pub);
      writes.catalog(e, RepoVocabulary.VERSION, ContentWrites.integer(version));
      skill.requires().forEach(p -> writes.catalog(e, RepoVocabulary.REQUIRES, RepoVocabulary.uri(p)));
      skill.adds().forEach(p -> writes.catalog(e, RepoVocabulary.ADDS, RepoVocabulary.uri(p)));
      skill.deletes().forEach(p -> writes.catalog(e, RepoVocabulary.DELETES, RepoVocabulary.uri(p)));
      for (int k = 0; k < skill.parameterTypes().size(); k++) {
        Node b = RepoVocabulary.uri(e.getURI() + "/parameter/" + (k + 1));
        writes.catalog(e, RepoVocabulary.HAS_PARAMETER, b);
        writes.catalog(b, ContentWrites.type(), RepoVocabulary.PARAMETER);
        writes.catalog(b, RepoVocabulary.POSITION, ContentWrites.integer(k + 1));
        String type = skill.parameterTypes().get(k);
        if (!type.isEmpty()) {
          writes.catalog(b, RepoVocabulary.PARAMETER_TYPE, RepoVocabulary.uri(type));
        }
      }
    }
    return new DomainEntry(g.getURI(), domain.name(), analysis.domainIri(), publisher, version, fileName, sha,
        skills.size());
  }
}
