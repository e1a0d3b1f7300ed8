<?xml version="1.0" encoding="utf-8"?>
<!-- 1000 instances of one shapegroup (an icosphere on a cube, two BSDFs) on a 40 x 25
     grid over a floor: instance k sits at column k % 40, row k // 40, turned 37 k
     degrees about y and scaled 0.6 + 0.4 ((7 k) % 10) / 9; every fifth is also
     stretched along x. A rectangle light above; box filter. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="-1"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 6, 7" target="0, 0, 0.5" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle" id="light">
        <transform name="to_world"><scale value="1.5"/><rotate x="1" angle="90"/><translate value="0.5, 5, 1"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 7, 6"/></emitter>
    </shape>
    <shape type="shapegroup" id="thing">
        <shape type="obj">
            <string name="filename" value="meshes/icosphere.obj"/>
            <transform name="to_world"><scale value="0.09"/><translate value="0, 0.17, 0"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
        </shape>
        <shape type="cube">
            <transform name="to_world"><scale x="0.04" y="0.08" z="0.04"/><translate value="0, 0.08, 0"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
        </shape>
    </shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="0"/><translate value="-4, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="37"/><translate value="-3.795, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="74"/><translate value="-3.59, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="111"/><translate value="-3.385, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="148"/><translate value="-3.179, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="185"/><translate value="-2.974, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="222"/><translate value="-2.769, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="259"/><translate value="-2.564, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="296"/><translate value="-2.359, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="333"/><translate value="-2.154, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="10"/><translate value="-1.949, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="47"/><translate value="-1.744, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="84"/><translate value="-1.538, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="121"/><translate value="-1.333, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="158"/><translate value="-1.128, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="195"/><translate value="-0.9231, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="232"/><translate value="-0.7179, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="269"/><translate value="-0.5128, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="306"/><translate value="-0.3077, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="343"/><translate value="-0.1026, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="20"/><translate value="0.1026, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="57"/><translate value="0.3077, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="94"/><translate value="0.5128, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="131"/><translate value="0.7179, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="168"/><translate value="0.9231, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="205"/><translate value="1.128, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="242"/><translate value="1.333, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="279"/><translate value="1.538, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="316"/><translate value="1.744, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="353"/><translate value="1.949, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="30"/><translate value="2.154, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="67"/><translate value="2.359, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="104"/><translate value="2.564, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="141"/><translate value="2.769, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="178"/><translate value="2.974, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="215"/><translate value="3.179, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="252"/><translate value="3.385, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="289"/><translate value="3.59, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="326"/><translate value="3.795, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="3"/><translate value="4, 0, -3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="40"/><translate value="-4, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="77"/><translate value="-3.795, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="114"/><translate value="-3.59, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="151"/><translate value="-3.385, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="188"/><translate value="-3.179, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="225"/><translate value="-2.974, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="262"/><translate value="-2.769, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="299"/><translate value="-2.564, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="336"/><translate value="-2.359, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="13"/><translate value="-2.154, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="50"/><translate value="-1.949, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="87"/><translate value="-1.744, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="124"/><translate value="-1.538, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="161"/><translate value="-1.333, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="198"/><translate value="-1.128, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="235"/><translate value="-0.9231, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="272"/><translate value="-0.7179, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="309"/><translate value="-0.5128, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="346"/><translate value="-0.3077, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="23"/><translate value="-0.1026, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="60"/><translate value="0.1026, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="97"/><translate value="0.3077, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="134"/><translate value="0.5128, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="171"/><translate value="0.7179, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="208"/><translate value="0.9231, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="245"/><translate value="1.128, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="282"/><translate value="1.333, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="319"/><translate value="1.538, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="356"/><translate value="1.744, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="33"/><translate value="1.949, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="70"/><translate value="2.154, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="107"/><translate value="2.359, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="144"/><translate value="2.564, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="181"/><translate value="2.769, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="218"/><translate value="2.974, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="255"/><translate value="3.179, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="292"/><translate value="3.385, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="329"/><translate value="3.59, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="6"/><translate value="3.795, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="43"/><translate value="4, 0, -2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="80"/><translate value="-4, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="117"/><translate value="-3.795, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="154"/><translate value="-3.59, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="191"/><translate value="-3.385, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="228"/><translate value="-3.179, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="265"/><translate value="-2.974, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="302"/><translate value="-2.769, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="339"/><translate value="-2.564, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="16"/><translate value="-2.359, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="53"/><translate value="-2.154, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="90"/><translate value="-1.949, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="127"/><translate value="-1.744, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="164"/><translate value="-1.538, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="201"/><translate value="-1.333, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="238"/><translate value="-1.128, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="275"/><translate value="-0.9231, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="312"/><translate value="-0.7179, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="349"/><translate value="-0.5128, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="26"/><translate value="-0.3077, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="63"/><translate value="-0.1026, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="100"/><translate value="0.1026, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="137"/><translate value="0.3077, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="174"/><translate value="0.5128, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="211"/><translate value="0.7179, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="248"/><translate value="0.9231, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="285"/><translate value="1.128, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="322"/><translate value="1.333, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="359"/><translate value="1.538, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="36"/><translate value="1.744, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="73"/><translate value="1.949, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="110"/><translate value="2.154, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="147"/><translate value="2.359, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="184"/><translate value="2.564, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="221"/><translate value="2.769, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="258"/><translate value="2.974, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="295"/><translate value="3.179, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="332"/><translate value="3.385, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="9"/><translate value="3.59, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="46"/><translate value="3.795, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="83"/><translate value="4, 0, -2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="120"/><translate value="-4, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="157"/><translate value="-3.795, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="194"/><translate value="-3.59, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="231"/><translate value="-3.385, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="268"/><translate value="-3.179, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="305"/><translate value="-2.974, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="342"/><translate value="-2.769, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="19"/><translate value="-2.564, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="56"/><translate value="-2.359, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="93"/><translate value="-2.154, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="130"/><translate value="-1.949, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="167"/><translate value="-1.744, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="204"/><translate value="-1.538, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="241"/><translate value="-1.333, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="278"/><translate value="-1.128, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="315"/><translate value="-0.9231, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="352"/><translate value="-0.7179, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="29"/><translate value="-0.5128, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="66"/><translate value="-0.3077, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="103"/><translate value="-0.1026, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="140"/><translate value="0.1026, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="177"/><translate value="0.3077, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="214"/><translate value="0.5128, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="251"/><translate value="0.7179, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="288"/><translate value="0.9231, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="325"/><translate value="1.128, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="2"/><translate value="1.333, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="39"/><translate value="1.538, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="76"/><translate value="1.744, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="113"/><translate value="1.949, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="150"/><translate value="2.154, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="187"/><translate value="2.359, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="224"/><translate value="2.564, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="261"/><translate value="2.769, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="298"/><translate value="2.974, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="335"/><translate value="3.179, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="12"/><translate value="3.385, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="49"/><translate value="3.59, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="86"/><translate value="3.795, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="123"/><translate value="4, 0, -2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="160"/><translate value="-4, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="197"/><translate value="-3.795, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="234"/><translate value="-3.59, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="271"/><translate value="-3.385, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="308"/><translate value="-3.179, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="345"/><translate value="-2.974, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="22"/><translate value="-2.769, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="59"/><translate value="-2.564, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="96"/><translate value="-2.359, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="133"/><translate value="-2.154, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="170"/><translate value="-1.949, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="207"/><translate value="-1.744, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="244"/><translate value="-1.538, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="281"/><translate value="-1.333, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="318"/><translate value="-1.128, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="355"/><translate value="-0.9231, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="32"/><translate value="-0.7179, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="69"/><translate value="-0.5128, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="106"/><translate value="-0.3077, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="143"/><translate value="-0.1026, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="180"/><translate value="0.1026, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="217"/><translate value="0.3077, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="254"/><translate value="0.5128, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="291"/><translate value="0.7179, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="328"/><translate value="0.9231, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="5"/><translate value="1.128, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="42"/><translate value="1.333, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="79"/><translate value="1.538, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="116"/><translate value="1.744, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="153"/><translate value="1.949, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="190"/><translate value="2.154, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="227"/><translate value="2.359, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="264"/><translate value="2.564, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="301"/><translate value="2.769, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="338"/><translate value="2.974, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="15"/><translate value="3.179, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="52"/><translate value="3.385, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="89"/><translate value="3.59, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="126"/><translate value="3.795, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="163"/><translate value="4, 0, -2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="200"/><translate value="-4, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="237"/><translate value="-3.795, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="274"/><translate value="-3.59, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="311"/><translate value="-3.385, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="348"/><translate value="-3.179, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="25"/><translate value="-2.974, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="62"/><translate value="-2.769, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="99"/><translate value="-2.564, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="136"/><translate value="-2.359, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="173"/><translate value="-2.154, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="210"/><translate value="-1.949, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="247"/><translate value="-1.744, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="284"/><translate value="-1.538, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="321"/><translate value="-1.333, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="358"/><translate value="-1.128, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="35"/><translate value="-0.9231, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="72"/><translate value="-0.7179, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="109"/><translate value="-0.5128, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="146"/><translate value="-0.3077, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="183"/><translate value="-0.1026, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="220"/><translate value="0.1026, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="257"/><translate value="0.3077, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="294"/><translate value="0.5128, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="331"/><translate value="0.7179, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="8"/><translate value="0.9231, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="45"/><translate value="1.128, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="82"/><translate value="1.333, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="119"/><translate value="1.538, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="156"/><translate value="1.744, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="193"/><translate value="1.949, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="230"/><translate value="2.154, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="267"/><translate value="2.359, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="304"/><translate value="2.564, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="341"/><translate value="2.769, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="18"/><translate value="2.974, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="55"/><translate value="3.179, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="92"/><translate value="3.385, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="129"/><translate value="3.59, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="166"/><translate value="3.795, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="203"/><translate value="4, 0, -1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="240"/><translate value="-4, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="277"/><translate value="-3.795, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="314"/><translate value="-3.59, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="351"/><translate value="-3.385, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="28"/><translate value="-3.179, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="65"/><translate value="-2.974, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="102"/><translate value="-2.769, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="139"/><translate value="-2.564, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="176"/><translate value="-2.359, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="213"/><translate value="-2.154, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="250"/><translate value="-1.949, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="287"/><translate value="-1.744, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="324"/><translate value="-1.538, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="1"/><translate value="-1.333, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="38"/><translate value="-1.128, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="75"/><translate value="-0.9231, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="112"/><translate value="-0.7179, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="149"/><translate value="-0.5128, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="186"/><translate value="-0.3077, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="223"/><translate value="-0.1026, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="260"/><translate value="0.1026, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="297"/><translate value="0.3077, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="334"/><translate value="0.5128, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="11"/><translate value="0.7179, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="48"/><translate value="0.9231, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="85"/><translate value="1.128, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="122"/><translate value="1.333, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="159"/><translate value="1.538, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="196"/><translate value="1.744, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="233"/><translate value="1.949, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="270"/><translate value="2.154, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="307"/><translate value="2.359, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="344"/><translate value="2.564, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="21"/><translate value="2.769, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="58"/><translate value="2.974, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="95"/><translate value="3.179, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="132"/><translate value="3.385, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="169"/><translate value="3.59, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="206"/><translate value="3.795, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="243"/><translate value="4, 0, -1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="280"/><translate value="-4, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="317"/><translate value="-3.795, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="354"/><translate value="-3.59, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="31"/><translate value="-3.385, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="68"/><translate value="-3.179, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="105"/><translate value="-2.974, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="142"/><translate value="-2.769, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="179"/><translate value="-2.564, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="216"/><translate value="-2.359, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="253"/><translate value="-2.154, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="290"/><translate value="-1.949, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="327"/><translate value="-1.744, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="4"/><translate value="-1.538, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="41"/><translate value="-1.333, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="78"/><translate value="-1.128, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="115"/><translate value="-0.9231, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="152"/><translate value="-0.7179, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="189"/><translate value="-0.5128, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="226"/><translate value="-0.3077, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="263"/><translate value="-0.1026, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="300"/><translate value="0.1026, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="337"/><translate value="0.3077, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="14"/><translate value="0.5128, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="51"/><translate value="0.7179, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="88"/><translate value="0.9231, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="125"/><translate value="1.128, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="162"/><translate value="1.333, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="199"/><translate value="1.538, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="236"/><translate value="1.744, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="273"/><translate value="1.949, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="310"/><translate value="2.154, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="347"/><translate value="2.359, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="24"/><translate value="2.564, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="61"/><translate value="2.769, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="98"/><translate value="2.974, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="135"/><translate value="3.179, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="172"/><translate value="3.385, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="209"/><translate value="3.59, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="246"/><translate value="3.795, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="283"/><translate value="4, 0, -1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="320"/><translate value="-4, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="357"/><translate value="-3.795, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="34"/><translate value="-3.59, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="71"/><translate value="-3.385, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="108"/><translate value="-3.179, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="145"/><translate value="-2.974, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="182"/><translate value="-2.769, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="219"/><translate value="-2.564, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="256"/><translate value="-2.359, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="293"/><translate value="-2.154, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="330"/><translate value="-1.949, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="7"/><translate value="-1.744, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="44"/><translate value="-1.538, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="81"/><translate value="-1.333, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="118"/><translate value="-1.128, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="155"/><translate value="-0.9231, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="192"/><translate value="-0.7179, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="229"/><translate value="-0.5128, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="266"/><translate value="-0.3077, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="303"/><translate value="-0.1026, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="340"/><translate value="0.1026, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="17"/><translate value="0.3077, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="54"/><translate value="0.5128, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="91"/><translate value="0.7179, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="128"/><translate value="0.9231, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="165"/><translate value="1.128, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="202"/><translate value="1.333, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="239"/><translate value="1.538, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="276"/><translate value="1.744, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="313"/><translate value="1.949, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="350"/><translate value="2.154, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="27"/><translate value="2.359, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="64"/><translate value="2.564, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="101"/><translate value="2.769, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="138"/><translate value="2.974, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="175"/><translate value="3.179, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="212"/><translate value="3.385, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="249"/><translate value="3.59, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="286"/><translate value="3.795, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="323"/><translate value="4, 0, -1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="0"/><translate value="-4, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="37"/><translate value="-3.795, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="74"/><translate value="-3.59, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="111"/><translate value="-3.385, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="148"/><translate value="-3.179, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="185"/><translate value="-2.974, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="222"/><translate value="-2.769, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="259"/><translate value="-2.564, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="296"/><translate value="-2.359, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="333"/><translate value="-2.154, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="10"/><translate value="-1.949, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="47"/><translate value="-1.744, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="84"/><translate value="-1.538, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="121"/><translate value="-1.333, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="158"/><translate value="-1.128, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="195"/><translate value="-0.9231, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="232"/><translate value="-0.7179, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="269"/><translate value="-0.5128, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="306"/><translate value="-0.3077, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="343"/><translate value="-0.1026, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="20"/><translate value="0.1026, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="57"/><translate value="0.3077, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="94"/><translate value="0.5128, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="131"/><translate value="0.7179, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="168"/><translate value="0.9231, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="205"/><translate value="1.128, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="242"/><translate value="1.333, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="279"/><translate value="1.538, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="316"/><translate value="1.744, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="353"/><translate value="1.949, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="30"/><translate value="2.154, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="67"/><translate value="2.359, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="104"/><translate value="2.564, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="141"/><translate value="2.769, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="178"/><translate value="2.974, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="215"/><translate value="3.179, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="252"/><translate value="3.385, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="289"/><translate value="3.59, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="326"/><translate value="3.795, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="3"/><translate value="4, 0, -0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="40"/><translate value="-4, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="77"/><translate value="-3.795, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="114"/><translate value="-3.59, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="151"/><translate value="-3.385, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="188"/><translate value="-3.179, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="225"/><translate value="-2.974, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="262"/><translate value="-2.769, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="299"/><translate value="-2.564, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="336"/><translate value="-2.359, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="13"/><translate value="-2.154, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="50"/><translate value="-1.949, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="87"/><translate value="-1.744, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="124"/><translate value="-1.538, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="161"/><translate value="-1.333, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="198"/><translate value="-1.128, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="235"/><translate value="-0.9231, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="272"/><translate value="-0.7179, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="309"/><translate value="-0.5128, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="346"/><translate value="-0.3077, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="23"/><translate value="-0.1026, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="60"/><translate value="0.1026, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="97"/><translate value="0.3077, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="134"/><translate value="0.5128, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="171"/><translate value="0.7179, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="208"/><translate value="0.9231, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="245"/><translate value="1.128, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="282"/><translate value="1.333, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="319"/><translate value="1.538, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="356"/><translate value="1.744, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="33"/><translate value="1.949, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="70"/><translate value="2.154, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="107"/><translate value="2.359, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="144"/><translate value="2.564, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="181"/><translate value="2.769, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="218"/><translate value="2.974, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="255"/><translate value="3.179, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="292"/><translate value="3.385, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="329"/><translate value="3.59, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="6"/><translate value="3.795, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="43"/><translate value="4, 0, -0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="80"/><translate value="-4, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="117"/><translate value="-3.795, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="154"/><translate value="-3.59, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="191"/><translate value="-3.385, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="228"/><translate value="-3.179, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="265"/><translate value="-2.974, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="302"/><translate value="-2.769, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="339"/><translate value="-2.564, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="16"/><translate value="-2.359, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="53"/><translate value="-2.154, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="90"/><translate value="-1.949, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="127"/><translate value="-1.744, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="164"/><translate value="-1.538, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="201"/><translate value="-1.333, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="238"/><translate value="-1.128, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="275"/><translate value="-0.9231, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="312"/><translate value="-0.7179, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="349"/><translate value="-0.5128, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="26"/><translate value="-0.3077, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="63"/><translate value="-0.1026, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="100"/><translate value="0.1026, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="137"/><translate value="0.3077, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="174"/><translate value="0.5128, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="211"/><translate value="0.7179, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="248"/><translate value="0.9231, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="285"/><translate value="1.128, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="322"/><translate value="1.333, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="359"/><translate value="1.538, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="36"/><translate value="1.744, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="73"/><translate value="1.949, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="110"/><translate value="2.154, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="147"/><translate value="2.359, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="184"/><translate value="2.564, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="221"/><translate value="2.769, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="258"/><translate value="2.974, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="295"/><translate value="3.179, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="332"/><translate value="3.385, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="9"/><translate value="3.59, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="46"/><translate value="3.795, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="83"/><translate value="4, 0, -0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="120"/><translate value="-4, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="157"/><translate value="-3.795, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="194"/><translate value="-3.59, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="231"/><translate value="-3.385, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="268"/><translate value="-3.179, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="305"/><translate value="-2.974, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="342"/><translate value="-2.769, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="19"/><translate value="-2.564, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="56"/><translate value="-2.359, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="93"/><translate value="-2.154, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="130"/><translate value="-1.949, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="167"/><translate value="-1.744, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="204"/><translate value="-1.538, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="241"/><translate value="-1.333, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="278"/><translate value="-1.128, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="315"/><translate value="-0.9231, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="352"/><translate value="-0.7179, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="29"/><translate value="-0.5128, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="66"/><translate value="-0.3077, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="103"/><translate value="-0.1026, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="140"/><translate value="0.1026, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="177"/><translate value="0.3077, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="214"/><translate value="0.5128, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="251"/><translate value="0.7179, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="288"/><translate value="0.9231, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="325"/><translate value="1.128, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="2"/><translate value="1.333, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="39"/><translate value="1.538, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="76"/><translate value="1.744, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="113"/><translate value="1.949, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="150"/><translate value="2.154, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="187"/><translate value="2.359, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="224"/><translate value="2.564, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="261"/><translate value="2.769, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="298"/><translate value="2.974, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="335"/><translate value="3.179, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="12"/><translate value="3.385, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="49"/><translate value="3.59, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="86"/><translate value="3.795, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="123"/><translate value="4, 0, 0"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="160"/><translate value="-4, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="197"/><translate value="-3.795, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="234"/><translate value="-3.59, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="271"/><translate value="-3.385, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="308"/><translate value="-3.179, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="345"/><translate value="-2.974, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="22"/><translate value="-2.769, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="59"/><translate value="-2.564, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="96"/><translate value="-2.359, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="133"/><translate value="-2.154, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="170"/><translate value="-1.949, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="207"/><translate value="-1.744, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="244"/><translate value="-1.538, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="281"/><translate value="-1.333, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="318"/><translate value="-1.128, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="355"/><translate value="-0.9231, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="32"/><translate value="-0.7179, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="69"/><translate value="-0.5128, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="106"/><translate value="-0.3077, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="143"/><translate value="-0.1026, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="180"/><translate value="0.1026, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="217"/><translate value="0.3077, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="254"/><translate value="0.5128, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="291"/><translate value="0.7179, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="328"/><translate value="0.9231, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="5"/><translate value="1.128, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="42"/><translate value="1.333, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="79"/><translate value="1.538, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="116"/><translate value="1.744, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="153"/><translate value="1.949, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="190"/><translate value="2.154, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="227"/><translate value="2.359, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="264"/><translate value="2.564, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="301"/><translate value="2.769, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="338"/><translate value="2.974, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="15"/><translate value="3.179, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="52"/><translate value="3.385, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="89"/><translate value="3.59, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="126"/><translate value="3.795, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="163"/><translate value="4, 0, 0.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="200"/><translate value="-4, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="237"/><translate value="-3.795, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="274"/><translate value="-3.59, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="311"/><translate value="-3.385, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="348"/><translate value="-3.179, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="25"/><translate value="-2.974, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="62"/><translate value="-2.769, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="99"/><translate value="-2.564, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="136"/><translate value="-2.359, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="173"/><translate value="-2.154, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="210"/><translate value="-1.949, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="247"/><translate value="-1.744, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="284"/><translate value="-1.538, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="321"/><translate value="-1.333, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="358"/><translate value="-1.128, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="35"/><translate value="-0.9231, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="72"/><translate value="-0.7179, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="109"/><translate value="-0.5128, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="146"/><translate value="-0.3077, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="183"/><translate value="-0.1026, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="220"/><translate value="0.1026, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="257"/><translate value="0.3077, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="294"/><translate value="0.5128, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="331"/><translate value="0.7179, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="8"/><translate value="0.9231, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="45"/><translate value="1.128, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="82"/><translate value="1.333, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="119"/><translate value="1.538, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="156"/><translate value="1.744, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="193"/><translate value="1.949, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="230"/><translate value="2.154, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="267"/><translate value="2.359, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="304"/><translate value="2.564, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="341"/><translate value="2.769, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="18"/><translate value="2.974, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="55"/><translate value="3.179, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="92"/><translate value="3.385, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="129"/><translate value="3.59, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="166"/><translate value="3.795, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="203"/><translate value="4, 0, 0.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="240"/><translate value="-4, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="277"/><translate value="-3.795, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="314"/><translate value="-3.59, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="351"/><translate value="-3.385, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="28"/><translate value="-3.179, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="65"/><translate value="-2.974, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="102"/><translate value="-2.769, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="139"/><translate value="-2.564, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="176"/><translate value="-2.359, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="213"/><translate value="-2.154, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="250"/><translate value="-1.949, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="287"/><translate value="-1.744, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="324"/><translate value="-1.538, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="1"/><translate value="-1.333, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="38"/><translate value="-1.128, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="75"/><translate value="-0.9231, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="112"/><translate value="-0.7179, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="149"/><translate value="-0.5128, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="186"/><translate value="-0.3077, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="223"/><translate value="-0.1026, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="260"/><translate value="0.1026, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="297"/><translate value="0.3077, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="334"/><translate value="0.5128, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="11"/><translate value="0.7179, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="48"/><translate value="0.9231, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="85"/><translate value="1.128, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="122"/><translate value="1.333, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="159"/><translate value="1.538, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="196"/><translate value="1.744, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="233"/><translate value="1.949, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="270"/><translate value="2.154, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="307"/><translate value="2.359, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="344"/><translate value="2.564, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="21"/><translate value="2.769, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="58"/><translate value="2.974, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="95"/><translate value="3.179, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="132"/><translate value="3.385, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="169"/><translate value="3.59, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="206"/><translate value="3.795, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="243"/><translate value="4, 0, 0.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="280"/><translate value="-4, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="317"/><translate value="-3.795, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="354"/><translate value="-3.59, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="31"/><translate value="-3.385, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="68"/><translate value="-3.179, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="105"/><translate value="-2.974, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="142"/><translate value="-2.769, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="179"/><translate value="-2.564, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="216"/><translate value="-2.359, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="253"/><translate value="-2.154, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="290"/><translate value="-1.949, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="327"/><translate value="-1.744, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="4"/><translate value="-1.538, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="41"/><translate value="-1.333, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="78"/><translate value="-1.128, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="115"/><translate value="-0.9231, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="152"/><translate value="-0.7179, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="189"/><translate value="-0.5128, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="226"/><translate value="-0.3077, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="263"/><translate value="-0.1026, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="300"/><translate value="0.1026, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="337"/><translate value="0.3077, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="14"/><translate value="0.5128, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="51"/><translate value="0.7179, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="88"/><translate value="0.9231, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="125"/><translate value="1.128, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="162"/><translate value="1.333, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="199"/><translate value="1.538, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="236"/><translate value="1.744, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="273"/><translate value="1.949, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="310"/><translate value="2.154, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="347"/><translate value="2.359, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="24"/><translate value="2.564, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="61"/><translate value="2.769, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="98"/><translate value="2.974, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="135"/><translate value="3.179, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="172"/><translate value="3.385, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="209"/><translate value="3.59, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="246"/><translate value="3.795, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="283"/><translate value="4, 0, 1"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="320"/><translate value="-4, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="357"/><translate value="-3.795, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="34"/><translate value="-3.59, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="71"/><translate value="-3.385, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="108"/><translate value="-3.179, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="145"/><translate value="-2.974, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="182"/><translate value="-2.769, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="219"/><translate value="-2.564, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="256"/><translate value="-2.359, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="293"/><translate value="-2.154, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="330"/><translate value="-1.949, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="7"/><translate value="-1.744, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="44"/><translate value="-1.538, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="81"/><translate value="-1.333, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="118"/><translate value="-1.128, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="155"/><translate value="-0.9231, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="192"/><translate value="-0.7179, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="229"/><translate value="-0.5128, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="266"/><translate value="-0.3077, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="303"/><translate value="-0.1026, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="340"/><translate value="0.1026, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="17"/><translate value="0.3077, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="54"/><translate value="0.5128, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="91"/><translate value="0.7179, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="128"/><translate value="0.9231, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="165"/><translate value="1.128, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="202"/><translate value="1.333, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="239"/><translate value="1.538, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="276"/><translate value="1.744, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="313"/><translate value="1.949, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="350"/><translate value="2.154, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="27"/><translate value="2.359, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="64"/><translate value="2.564, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="101"/><translate value="2.769, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="138"/><translate value="2.974, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="175"/><translate value="3.179, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="212"/><translate value="3.385, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="249"/><translate value="3.59, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="286"/><translate value="3.795, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="323"/><translate value="4, 0, 1.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="0"/><translate value="-4, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="37"/><translate value="-3.795, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="74"/><translate value="-3.59, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="111"/><translate value="-3.385, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="148"/><translate value="-3.179, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="185"/><translate value="-2.974, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="222"/><translate value="-2.769, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="259"/><translate value="-2.564, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="296"/><translate value="-2.359, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="333"/><translate value="-2.154, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="10"/><translate value="-1.949, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="47"/><translate value="-1.744, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="84"/><translate value="-1.538, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="121"/><translate value="-1.333, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="158"/><translate value="-1.128, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="195"/><translate value="-0.9231, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="232"/><translate value="-0.7179, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="269"/><translate value="-0.5128, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="306"/><translate value="-0.3077, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="343"/><translate value="-0.1026, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="20"/><translate value="0.1026, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="57"/><translate value="0.3077, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="94"/><translate value="0.5128, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="131"/><translate value="0.7179, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="168"/><translate value="0.9231, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="205"/><translate value="1.128, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="242"/><translate value="1.333, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="279"/><translate value="1.538, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="316"/><translate value="1.744, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="353"/><translate value="1.949, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="30"/><translate value="2.154, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="67"/><translate value="2.359, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="104"/><translate value="2.564, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="141"/><translate value="2.769, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="178"/><translate value="2.974, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="215"/><translate value="3.179, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="252"/><translate value="3.385, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="289"/><translate value="3.59, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="326"/><translate value="3.795, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="3"/><translate value="4, 0, 1.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="40"/><translate value="-4, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="77"/><translate value="-3.795, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="114"/><translate value="-3.59, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="151"/><translate value="-3.385, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="188"/><translate value="-3.179, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="225"/><translate value="-2.974, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="262"/><translate value="-2.769, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="299"/><translate value="-2.564, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="336"/><translate value="-2.359, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="13"/><translate value="-2.154, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="50"/><translate value="-1.949, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="87"/><translate value="-1.744, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="124"/><translate value="-1.538, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="161"/><translate value="-1.333, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="198"/><translate value="-1.128, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="235"/><translate value="-0.9231, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="272"/><translate value="-0.7179, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="309"/><translate value="-0.5128, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="346"/><translate value="-0.3077, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="23"/><translate value="-0.1026, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="60"/><translate value="0.1026, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="97"/><translate value="0.3077, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="134"/><translate value="0.5128, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="171"/><translate value="0.7179, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="208"/><translate value="0.9231, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="245"/><translate value="1.128, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="282"/><translate value="1.333, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="319"/><translate value="1.538, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="356"/><translate value="1.744, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="33"/><translate value="1.949, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="70"/><translate value="2.154, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="107"/><translate value="2.359, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="144"/><translate value="2.564, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="181"/><translate value="2.769, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="218"/><translate value="2.974, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="255"/><translate value="3.179, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="292"/><translate value="3.385, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="329"/><translate value="3.59, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="6"/><translate value="3.795, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="43"/><translate value="4, 0, 1.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="80"/><translate value="-4, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="117"/><translate value="-3.795, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="154"/><translate value="-3.59, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="191"/><translate value="-3.385, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="228"/><translate value="-3.179, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="265"/><translate value="-2.974, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="302"/><translate value="-2.769, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="339"/><translate value="-2.564, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="16"/><translate value="-2.359, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="53"/><translate value="-2.154, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="90"/><translate value="-1.949, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="127"/><translate value="-1.744, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="164"/><translate value="-1.538, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="201"/><translate value="-1.333, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="238"/><translate value="-1.128, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="275"/><translate value="-0.9231, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="312"/><translate value="-0.7179, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="349"/><translate value="-0.5128, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="26"/><translate value="-0.3077, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="63"/><translate value="-0.1026, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="100"/><translate value="0.1026, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="137"/><translate value="0.3077, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="174"/><translate value="0.5128, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="211"/><translate value="0.7179, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="248"/><translate value="0.9231, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="285"/><translate value="1.128, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="322"/><translate value="1.333, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="359"/><translate value="1.538, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="36"/><translate value="1.744, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="73"/><translate value="1.949, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="110"/><translate value="2.154, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="147"/><translate value="2.359, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="184"/><translate value="2.564, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="221"/><translate value="2.769, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="258"/><translate value="2.974, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="295"/><translate value="3.179, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="332"/><translate value="3.385, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="9"/><translate value="3.59, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="46"/><translate value="3.795, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="83"/><translate value="4, 0, 2"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="120"/><translate value="-4, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="157"/><translate value="-3.795, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="194"/><translate value="-3.59, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="231"/><translate value="-3.385, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="268"/><translate value="-3.179, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="305"/><translate value="-2.974, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="342"/><translate value="-2.769, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="19"/><translate value="-2.564, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="56"/><translate value="-2.359, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="93"/><translate value="-2.154, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="130"/><translate value="-1.949, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="167"/><translate value="-1.744, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="204"/><translate value="-1.538, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="241"/><translate value="-1.333, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="278"/><translate value="-1.128, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="315"/><translate value="-0.9231, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="352"/><translate value="-0.7179, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="29"/><translate value="-0.5128, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="66"/><translate value="-0.3077, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="103"/><translate value="-0.1026, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="140"/><translate value="0.1026, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="177"/><translate value="0.3077, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="214"/><translate value="0.5128, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="251"/><translate value="0.7179, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="288"/><translate value="0.9231, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="325"/><translate value="1.128, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="2"/><translate value="1.333, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="39"/><translate value="1.538, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="76"/><translate value="1.744, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="113"/><translate value="1.949, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="150"/><translate value="2.154, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="187"/><translate value="2.359, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="224"/><translate value="2.564, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="261"/><translate value="2.769, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="298"/><translate value="2.974, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="335"/><translate value="3.179, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="12"/><translate value="3.385, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="49"/><translate value="3.59, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="86"/><translate value="3.795, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="123"/><translate value="4, 0, 2.25"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="160"/><translate value="-4, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="197"/><translate value="-3.795, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="234"/><translate value="-3.59, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="271"/><translate value="-3.385, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="308"/><translate value="-3.179, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="345"/><translate value="-2.974, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="22"/><translate value="-2.769, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="59"/><translate value="-2.564, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="96"/><translate value="-2.359, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="133"/><translate value="-2.154, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="170"/><translate value="-1.949, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="207"/><translate value="-1.744, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="244"/><translate value="-1.538, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="281"/><translate value="-1.333, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="318"/><translate value="-1.128, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="355"/><translate value="-0.9231, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="32"/><translate value="-0.7179, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="69"/><translate value="-0.5128, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="106"/><translate value="-0.3077, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="143"/><translate value="-0.1026, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="180"/><translate value="0.1026, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="217"/><translate value="0.3077, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="254"/><translate value="0.5128, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="291"/><translate value="0.7179, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="328"/><translate value="0.9231, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="5"/><translate value="1.128, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="42"/><translate value="1.333, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="79"/><translate value="1.538, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="116"/><translate value="1.744, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="153"/><translate value="1.949, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="190"/><translate value="2.154, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="227"/><translate value="2.359, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="264"/><translate value="2.564, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="301"/><translate value="2.769, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="338"/><translate value="2.974, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="15"/><translate value="3.179, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="52"/><translate value="3.385, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="89"/><translate value="3.59, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="126"/><translate value="3.795, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="163"/><translate value="4, 0, 2.5"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="200"/><translate value="-4, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="237"/><translate value="-3.795, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="274"/><translate value="-3.59, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="311"/><translate value="-3.385, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="348"/><translate value="-3.179, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="25"/><translate value="-2.974, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="62"/><translate value="-2.769, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="99"/><translate value="-2.564, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="136"/><translate value="-2.359, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="173"/><translate value="-2.154, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="210"/><translate value="-1.949, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="247"/><translate value="-1.744, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="284"/><translate value="-1.538, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="321"/><translate value="-1.333, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="358"/><translate value="-1.128, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="35"/><translate value="-0.9231, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="72"/><translate value="-0.7179, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="109"/><translate value="-0.5128, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="146"/><translate value="-0.3077, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="183"/><translate value="-0.1026, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="220"/><translate value="0.1026, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="257"/><translate value="0.3077, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="294"/><translate value="0.5128, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="331"/><translate value="0.7179, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="8"/><translate value="0.9231, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="45"/><translate value="1.128, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="82"/><translate value="1.333, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="119"/><translate value="1.538, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="156"/><translate value="1.744, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="193"/><translate value="1.949, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="230"/><translate value="2.154, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="267"/><translate value="2.359, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="304"/><translate value="2.564, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="341"/><translate value="2.769, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="18"/><translate value="2.974, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="55"/><translate value="3.179, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="92"/><translate value="3.385, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="129"/><translate value="3.59, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="166"/><translate value="3.795, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="203"/><translate value="4, 0, 2.75"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="240"/><translate value="-4, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="277"/><translate value="-3.795, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="314"/><translate value="-3.59, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="351"/><translate value="-3.385, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="28"/><translate value="-3.179, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="65"/><translate value="-2.974, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="102"/><translate value="-2.769, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="139"/><translate value="-2.564, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="176"/><translate value="-2.359, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="213"/><translate value="-2.154, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="250"/><translate value="-1.949, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="287"/><translate value="-1.744, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="324"/><translate value="-1.538, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="1"/><translate value="-1.333, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="38"/><translate value="-1.128, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="75"/><translate value="-0.9231, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="112"/><translate value="-0.7179, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="149"/><translate value="-0.5128, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="186"/><translate value="-0.3077, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="223"/><translate value="-0.1026, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="260"/><translate value="0.1026, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="297"/><translate value="0.3077, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="334"/><translate value="0.5128, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="11"/><translate value="0.7179, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="48"/><translate value="0.9231, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="85"/><translate value="1.128, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="122"/><translate value="1.333, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="159"/><translate value="1.538, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="196"/><translate value="1.744, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="233"/><translate value="1.949, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="0.96" y="0.6" z="0.6"/><rotate y="1" angle="270"/><translate value="2.154, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9111"/><rotate y="1" angle="307"/><translate value="2.359, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7778"/><rotate y="1" angle="344"/><translate value="2.564, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6444"/><rotate y="1" angle="21"/><translate value="2.769, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.9556"/><rotate y="1" angle="58"/><translate value="2.974, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale x="1.316" y="0.8222" z="0.8222"/><rotate y="1" angle="95"/><translate value="3.179, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.6889"/><rotate y="1" angle="132"/><translate value="3.385, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="1"/><rotate y="1" angle="169"/><translate value="3.59, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.8667"/><rotate y="1" angle="206"/><translate value="3.795, 0, 3"/></transform></shape>
    <shape type="instance"><ref id="thing"/><transform name="to_world"><scale value="0.7333"/><rotate y="1" angle="243"/><translate value="4, 0, 3"/></transform></shape>
</scene>
