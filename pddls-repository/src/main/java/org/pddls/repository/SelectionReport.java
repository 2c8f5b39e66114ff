package org.pddls.repository;

import java.util.List;

/**
 * A {@link SkillSelection} as a JSON member, {@code "pddls:skillSelection": {...}}, added to
 * {@code resolution.jsonld} and to a plan's JSON and JSON-LD: for each selected skill its repository IRI,
 * publisher, version and the needed predicate that selected it; the skills considered and not selected,
 * counted. Keys are compact IRIs of the {@code uri:pddls#} vocabulary (both documents define the
 * {@code pddls} prefix); IRIs are {@code @id} objects. Deterministic: the selection's own order.
 */
public final class SelectionReport {

  private SelectionReport() {}

  /** The member's text, without a trailing comma, indented by two spaces. */
  public static String member(SkillSelection s) {
    StringBuilder sb = new StringBuilder();
    sb.append("  \"pddls:skillSelection\": {\n");
    sb.append("    \"@type\": \"pddls:SkillSelection\",\n");
    sb.append("    \"pddls:selectionMode\": ").append(string(s.mode())).append(",\n");
    sb.append("    \"pddls:primaryDomain\": ").append(string(s.primaryDomain().name())).append(",\n");
    sb.append("    \"pddls:skillsConsidered\": ").append(s.considered()).append(",\n");
    sb.append("    \"pddls:skillsNotSelected\": ").append(s.notSelected()).append(",\n");
    sb.append("    \"pddls:selectedSkill\": {\"@list\": [");
    List<SelectedSkill> selected = s.selected();
    for (int i = 0; i < selected.size(); i++) {
      SelectedSkill k = selected.get(i);
      sb.append(i == 0 ? "\n" : ",\n");
      sb.append("      {\"@type\": \"pddls:SelectedSkill\", \"pddls:skillIri\": ").append(id(k.iri()))
          .append(", \"pddls:skillName\": ").append(string(k.name()))
          .append(", \"pddls:domainName\": ").append(string(k.domain()))
          .append(", \"dcterms:publisher\": ").append(id(k.publisher()))
          .append(", \"pddls:version\": ").append(k.version())
          .append(", \"pddls:reason\": ").append(string(k.reason()));
      if (k.neededPredicate() != null) {
        sb.append(", \"pddls:selectedFor\": ").append(id(k.neededPredicate()));
      }
      sb.append('}');
    }
    sb.append(selected.isEmpty() ? "]}" : "\n    ]}");
    if (!s.dropped().isEmpty()) {
      sb.append(",\n    \"pddls:droppedSkill\": [");
      for (int i = 0; i < s.dropped().size(); i++) {
        sb.append(i == 0 ? "" : ", ").append(id(s.dropped().get(i)));
      }
      sb.append(']');
    }
    sb.append("\n  }");
    return sb.toString();
  }

  /**
   * {@code json}, a JSON object's text, with the member added last. The {@code dcterms} prefix is declared in
   * the member's own scope so that JSON-LD readers expand it.
   */
  public static String addTo(String json, SkillSelection s) {
    int end = json.lastIndexOf('}');
    if (end < 0) {
      throw new IllegalArgumentException("not a JSON object");
    }
    String head = json.substring(0, end).stripTrailing();
    String member = member(s).replaceFirst("\\{\n", "{\n    \"@context\": {\"dcterms\": \"http://purl.org/dc/terms/\"},\n");
    return head + ",\n" + member + "\n}" + json.substring(end + 1);
  }

  private static String id(String iri) {
    return "{\"@id\": " + string(iri) + "}";
  }

  private static String string(String s) {
    StringBuilder sb = new StringBuilder("\"");
    for (char c : s.toCharArray()) {
      switch (c) {
        case '"' -> sb.append("\\\"");
        case '\\' -> sb.append("\\\\");
        case '\n' -> sb.append("\\n");
        case '\r' -> sb.append("\\r");
        case '\t' -> sb.append("\\t");
        default -> {
          if (c < 0x20) {
            sb.append(String.format("\\u%04x", (int) c));
          } else {
            sb.append(c);
          }
        }
      }
    }
    return sb.append('"').toString();
  }
}
