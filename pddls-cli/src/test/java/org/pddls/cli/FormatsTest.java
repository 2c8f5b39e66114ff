package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.io.DocumentFormats;

/** The core text formats are found through the SPI, by name and by extension. */
class FormatsTest {

  @ParameterizedTest
  @CsvSource({"pddls, domain.pddls", "pddl, DOMAIN.PDDL", "pddls, archive.v2.pddls"})
  void coreFormatsAreRegistered(String name, String fileName) {
    DocumentFormats formats = DocumentFormats.load();
    DocumentFormat byName = formats.byName(name).orElseThrow();
    assertTrue(byName.canRead() && byName.canWrite());
    assertEquals(name, formats.forFile(Path.of(fileName)).orElseThrow().name());
  }
}
