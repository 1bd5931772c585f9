<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="OFFReader" class="vtkOFFReader" label="OFF Reader">
      <Documentation
        long_help="Read Object File Format (.off) polygon meshes."
        short_help="Read OFF meshes.">
        Reads the ASCII OFF format of Geomview and of most mesh repositories: an optional
        header keyword (OFF, COFF, NOFF, CNOFF, STOFF, ...), the counts "vertices faces
        edges", one vertex per line (extra values such as colours, normals or texture
        coordinates are ignored) and one face per line (n i0 ... in-1). '#' starts a comment.
        Faces of any size become polygons. Binary OFF and 4D/nD variants are refused with an
        error naming the problem; a malformed or truncated file fails with the line number.
      </Documentation>

      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>
          The .off file to read.
        </Documentation>
      </StringVectorProperty>

      <Hints>
        <ReaderFactory extensions="off"
                       file_description="Object File Format (Curvature Cycles)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
