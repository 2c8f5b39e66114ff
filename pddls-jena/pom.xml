<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.pddls</groupId>
    <artifactId>pddls-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>pddls-jena</artifactId>
  <name>PDDLS Jena</name>
  <description>Linked data: :context as JSON-LD 1.1, PDDL-JSON, PDDL-JSON-LD and RDF through Apache Jena.</description>

  <dependencies>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.apache.jena</groupId>
      <artifactId>jena-arq</artifactId>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.networknt</groupId>
      <artifactId>json-schema-validator</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
      </resource>
      <!-- The vocabularies live once, in the top-level ontologies/ folder; the jar serves them from the class
           path (the JSON-LD context is never fetched). -->
      <resource>
        <directory>${project.basedir}/../ontologies</directory>
        <targetPath>org/pddls/jena/rdf/vocab</targetPath>
        <includes>
          <include>pddl.ttl</include>
          <include>pddls.ttl</include>
          <include>pddl-context.jsonld</include>
          <include>plan-context.jsonld</include>
        </includes>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <!-- Test fixtures (inputs, generated knowledge) shared with the benchmarks' timing classes. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
