<?xml version="1.0" encoding="UTF-8"?>
<!-- edgedata as sumo writes it, with a configuration comment first
<configuration><input><net-file value="n.net.xml"/></input></configuration>
-->
<meandata xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <interval begin="53990.00" end="61000.00" id="counts">
        <edge id="-2433#6" sampledSeconds="26.4" entered="202" left="0"/>
        <edge id="259708#1" entered="431"/> <!-- a comment after an edge -->
        <edge id=":junction_0" entered="7"/>
    </interval>
    <interval begin="61000" end="62000"><edge id="x" entered="1"/></interval>
</meandata>
