package org.pddls.repository;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import java.util.List;
import org.pddls.jena.json.Jsons;

/**
 * A repository's listing as JSON, the one shape {@code pddls repo list --format json} prints and the service's
 * {@code GET /skills} answers: {@code {"skills": [SKILL...], "knowledge": [{"graph", "file", "publisher",
 * "sha256", "triples"}]}}, each skill {@link #skill}.
 */
public final class RepositoryListing {

  private RepositoryListing() {}

  /** The skills that pass {@code filter} and every knowledge graph. */
  public static JsonObject of(SkillRepository repository, SkillFilter filter) {
    return json(repository.skills(filter), repository.knowledge());
  }

  public static JsonObject json(List<SkillEntry> skills, List<KnowledgeEntry> knowledge) {
    JsonArrayBuilder s = Jsons.PROVIDER.createArrayBuilder();
    skills.forEach(k -> s.add(skill(k)));
    JsonArrayBuilder g = Jsons.PROVIDER.createArrayBuilder();
    for (KnowledgeEntry k : knowledge) {
      g.add(Jsons.PROVIDER.createObjectBuilder().add("graph", k.graph()).add("file", k.fileName())
          .add("publisher", k.publisher()).add("sha256", k.sha256()).add("triples", k.triples()));
    }
    return Jsons.PROVIDER.createObjectBuilder().add("skills", s).add("knowledge", g).build();
  }

  /**
   * One skill: {@code {"iri", "name", "domain", "publisher", "version", "parameterTypes", "requires", "adds",
   * "deletes"}}.
   */
  public static JsonObject skill(SkillEntry k) {
    return Jsons.PROVIDER.createObjectBuilder().add("iri", k.iri()).add("name", k.name()).add("domain", k.domain())
        .add("publisher", k.publisher()).add("version", k.version())
        .add("parameterTypes", Jsons.PROVIDER.createArrayBuilder(k.parameterTypes()))
        .add("requires", Jsons.PROVIDER.createArrayBuilder(k.requires())).add("adds", Jsons.PROVIDER.createArrayBuilder(k.adds()))
        .add("deletes", Jsons.PROVIDER.createArrayBuilder(k.deletes())).build();
  }
}
