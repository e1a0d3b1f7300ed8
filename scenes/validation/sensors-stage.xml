<?xml version="1.0" encoding="utf-8"?>
<!-- The stage the sensor scenes (thinlens.xml, orthographic.xml, meters.xml, irradiancemeter.xml) include: a floor, a lamp, a dim sky, a cube and a sphere at different depths. -->
<scene version="3.0.0">
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.5"/><rotate x="1" angle="90"/><translate value="-0.8, 2.2, 0"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.2, 0.25, 0.3"/></emitter>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="35"/><translate value="-1.1, 0.3, -1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="0.4" z="0.8"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.9"/></bsdf>
    </shape>
</scene>
