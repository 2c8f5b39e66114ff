package org.pddls.reasoning.kb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.nio.charset.Charset;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;
import org.pddls.core.diag.ErrorHandler;

/** External entities are never read, and entity expansion fails fast, in every XML syntax. */
class XmlSafetyTest {

  private static final String SECRET = "TOP-SECRET-VALUE";

  @TempDir Path dir;

  @ParameterizedTest(name = "{0}: external entity not read")
  @EnumSource(value = KnowledgeFormat.class, names = {"RDF_XML", "OWL_XML"})
  void externalEntityIsNotRead(KnowledgeFormat format) throws IOException {
    Path secret = Files.writeString(dir.resolve("secret.txt"), SECRET);
    String doctype = "<!DOCTYPE r [<!ENTITY xxe SYSTEM \"" + secret.toUri() + "\">]>\n";
    Path file = Files.writeString(dir.resolve("xxe." + format.extensions().get(0)), document(format, doctype, "&xxe;"));
    KnowledgeException e = assertThrows(KnowledgeException.class, () -> load(file));
    assertEquals("xml-unsafe", e.errors().get(0).code());
    assertFalse(e.getMessage().contains(SECRET));
  }

  /** The same refusal whatever the encoding: the guard reads the text the XML parser would read. */
  @ParameterizedTest(name = "{0} in {1}, byte order mark {2}: refused")
  @CsvSource({
      "RDF_XML, UTF-8, false", "RDF_XML, UTF-8, true", "RDF_XML, UTF-16LE, true", "RDF_XML, UTF-16LE, false",
      "RDF_XML, UTF-16BE, true", "RDF_XML, UTF-16BE, false", "RDF_XML, IBM037, false",
      "OWL_XML, UTF-16LE, true", "OWL_XML, UTF-16BE, false", "OWL_XML, IBM037, false"})
  void externalEntityIsRefusedInEveryEncoding(KnowledgeFormat format, String encoding, boolean bom)
      throws IOException {
    Path secret = Files.writeString(dir.resolve("secret.txt"), SECRET);
    String doctype = "<!DOCTYPE r [<!ENTITY xxe SYSTEM \"" + secret.toUri() + "\">]>\n";
    String text = document(format, doctype, "&xxe;")
        .replace("<?xml version=\"1.0\"?>", "<?xml version=\"1.0\" encoding=\"" + encoding + "\"?>");
    byte[] body = text.getBytes(Charset.forName(encoding));
    byte[] mark = !bom ? new byte[0] : switch (encoding) {
      case "UTF-8" -> new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF};
      case "UTF-16LE" -> new byte[] {(byte) 0xFF, (byte) 0xFE};
      default -> new byte[] {(byte) 0xFE, (byte) 0xFF};
    };
    byte[] content = new byte[mark.length + body.length];
    System.arraycopy(mark, 0, content, 0, mark.length);
    System.arraycopy(body, 0, content, mark.length, body.length);
    Path file = Files.write(dir.resolve("xxe-" + encoding + bom + "." + format.extensions().get(0)), content);
    KnowledgeException e = assertThrows(KnowledgeException.class, () -> load(file));
    assertEquals("xml-unsafe", e.errors().get(0).code());
    assertFalse(e.getMessage().contains(SECRET));
  }

  /**
   * The internal subset is read as XML reads it: a {@code ]>} in a comment or an entity's value does not end
   * it, a DOCTYPE after a long comment is still seen, and UTF-32 with a byte order mark is decoded.
   */
  @ParameterizedTest(name = "{0}, {1}: refused")
  @CsvSource({
      "RDF_XML, comment", "RDF_XML, value", "RDF_XML, long-comment", "RDF_XML, utf-32",
      "OWL_XML, comment", "OWL_XML, value", "OWL_XML, long-comment", "OWL_XML, utf-32"})
  void externalEntityIsRefusedWhereverTheSubsetHidesIt(KnowledgeFormat format, String disguise)
      throws IOException {
    Path secret = Files.writeString(dir.resolve("secret.txt"), SECRET);
    String external = "<!ENTITY xxe SYSTEM \"" + secret.toUri() + "\">";
    String doctype = switch (disguise) {
      case "comment" -> "<!DOCTYPE r [ <!-- ]> --> " + external + " ]>\n";
      case "value" -> "<!DOCTYPE r [ <!ENTITY a \"]>\"> " + external + " ]>\n";
      case "long-comment" -> "<!--" + "x".repeat(1_100_000) + "-->\n<!DOCTYPE r [" + external + "]>\n";
      default -> "<!DOCTYPE r [" + external + "]>\n";
    };
    String text = document(format, doctype, "&xxe;");
    byte[] content = disguise.equals("utf-32")
        ? ("\uFEFF" + text.replace("<?xml version=\"1.0\"?>", "<?xml version=\"1.0\" encoding=\"UTF-32\"?>"))
            .getBytes(Charset.forName("UTF-32BE"))
        : text.getBytes(java.nio.charset.StandardCharsets.UTF_8);
    Path file = Files.write(dir.resolve("xxe-" + disguise + "." + format.extensions().get(0)), content);
    KnowledgeException e = assertThrows(KnowledgeException.class, () -> load(file));
    assertEquals("xml-unsafe", e.errors().get(0).code());
    assertFalse(e.getMessage().contains(SECRET));
  }

  @ParameterizedTest(name = "{0}: internal entities and comments in the subset pass")
  @EnumSource(value = KnowledgeFormat.class, names = {"RDF_XML", "OWL_XML"})
  void internalEntitiesPass(KnowledgeFormat format) throws IOException {
    String doctype = "<!DOCTYPE r [ <!-- the ]> of a comment --> <!ENTITY label 'a ]> label'> ]>\n";
    Path file = Files.writeString(dir.resolve("ok." + format.extensions().get(0)), document(format, doctype, "&label;"));
    assertEquals(false, load(file) == null);
  }

  @ParameterizedTest(name = "{0}: billion laughs fails fast")
  @EnumSource(value = KnowledgeFormat.class, names = {"RDF_XML", "OWL_XML"})
  void billionLaughsFailsFast(KnowledgeFormat format) throws IOException {
    StringBuilder doctype = new StringBuilder("<!DOCTYPE r [\n<!ENTITY lol0 \"lol\">\n");
    for (int i = 1; i <= 9; i++) {
      String prev = "&lol" + (i - 1) + ";";
      doctype.append("<!ENTITY lol").append(i).append(" \"").append(prev.repeat(10)).append("\">\n");
    }
    doctype.append("]>\n");
    Path file = Files.writeString(dir.resolve("lol." + format.extensions().get(0)), document(format, doctype.toString(), "&lol9;"));
    assertTimeoutPreemptively(Duration.ofSeconds(10), () -> assertThrows(KnowledgeException.class, () -> load(file)));
  }

  private static KnowledgeBase load(Path file) {
    return KnowledgeBase.builder().add(file).build(ErrorHandler.silent());
  }

  private static String document(KnowledgeFormat format, String doctype, String entity) {
    if (format == KnowledgeFormat.RDF_XML) {
      return "<?xml version=\"1.0\"?>\n" + doctype
          + "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://example.org/kb#\">\n"
          + "  <rdf:Description rdf:about=\"http://example.org/kb#a\"><ex:label>" + entity + "</ex:label></rdf:Description>\n"
          + "</rdf:RDF>\n";
    }
    return "<?xml version=\"1.0\"?>\n" + doctype
        + "<Ontology xmlns=\"http://www.w3.org/2002/07/owl#\" ontologyIRI=\"http://example.org/kb\">\n"
        + "  <AnnotationAssertion><AnnotationProperty IRI=\"http://www.w3.org/2000/01/rdf-schema#label\"/>"
        + "<IRI>http://example.org/kb#a</IRI><Literal>" + entity + "</Literal></AnnotationAssertion>\n"
        + "</Ontology>\n";
  }
}
