package org.pddls.repository.internal;

import jakarta.json.JsonObject;
import jakarta.json.JsonReader;
import jakarta.json.JsonValue;
import java.io.StringReader;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.Locale;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.json.Jsons;
import org.pddls.jena.json.PddlJson;
import org.pddls.jena.rdf.PddlRdf;

/**
 * Reads a domain from its text, by its file name's extension: {@code .json} PDDL-JSON, {@code .jsonld}
 * PDDL-JSON-LD, anything else PDDL(S) text. The same function reads a file being added and a domain's text
 * back from the store, so that what is stored is what is planned.
 */
public final class Documents {

  private Documents() {}

  public static String extension(String fileName) {
    int dot = fileName.lastIndexOf('.');
    return dot < 0 ? "" : fileName.substring(dot + 1).toLowerCase(Locale.ROOT);
  }

  /** True for a file the repository takes as a domain (or a problem, refused later), false for knowledge. */
  public static boolean isPddlDocument(String fileName, String text) {
    String ext = extension(fileName);
    if (ext.equals("pddl") || ext.equals("pddls")) {
      return true;
    }
    if (!ext.equals("json") && !ext.equals("jsonld")) {
      return false;
    }
    // PDDL-JSON and PDDL-JSON-LD documents are typed pddl:Domain / pddl:Problem; other JSON-LD is knowledge.
    try (JsonReader r = Jsons.PROVIDER.createReader(new StringReader(text))) {
      JsonValue v = r.readValue();
      if (v instanceof JsonObject o && o.get("@type") != null) {
        String type = o.get("@type").toString();
        return type.contains("pddl:Domain") || type.contains("pddl:Problem");
      }
    } catch (RuntimeException e) {
      return ext.equals("json");
    }
    return false;
  }

  public static PddlDocument read(String text, String sourceName, ErrorHandler handler) {
    return switch (extension(sourceName)) {
      case "json" -> PddlJson.create().read(text, sourceName, handler);
      case "jsonld" -> {
        PddlRdf rdf = PddlRdf.create();
        yield rdf.fromRdf(rdf.jsonLdToRdf(text, sourceName, handler), sourceName, handler);
      }
      default -> PddlParser.create().parse(text, sourceName, handler);
    };
  }

  /** The bytes as UTF-8 text, strictly: export must give back exactly these bytes. */
  public static String utf8(byte[] bytes, String sourceName) {
    try {
      return StandardCharsets.UTF_8.newDecoder()
          .onMalformedInput(CodingErrorAction.REPORT)
          .onUnmappableCharacter(CodingErrorAction.REPORT)
          .decode(ByteBuffer.wrap(bytes)).toString();
    } catch (CharacterCodingException e) {
      throw new InputException(Diagnostic.error(new SourceSpan(sourceName, 0, 0, 0, 0), "repo-not-utf8",
          "is not UTF-8 text", "save it as UTF-8"));
    }
  }
}
