<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <groupId>org.pddls.it</groupId>
  <artifactId>broken-domain</artifactId>
  <version>1.0</version>
  <packaging>pom</packaging>
  <properties>
    <pddls.version>@project.version@</pddls.version>
  </properties>
  <build>
    <plugins>
      <plugin>
        <groupId>org.pddls</groupId>
        <artifactId>pddls-maven-plugin</artifactId>
        <version>${pddls.version}</version>
        <executions><execution><goals><goal>check</goal><goal>plan</goal></goals></execution></executions>
        <configuration>
          <scenarios>
            <scenario>
              <domains><domain>src/main/pddls/domain.pddls</domain></domains>
              <problem>src/main/pddls/problem.pddls</problem>
              <knowledge><file>src/main/knowledge/commonsense.ttl</file><file>src/main/knowledge/scene.ttl</file></knowledge>
              <expect>solvable</expect>
              <maxSteps>1</maxSteps>
            </scenario>

          </scenarios>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
