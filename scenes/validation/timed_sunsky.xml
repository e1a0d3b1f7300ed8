<?xml version="1.0" encoding="utf-8"?>
<!-- sunsky.xml's scene under the sky and sun of ten days of May, 9:00 to 17:00 each day
     (timed_sunsky): the sensor's shutter is open over the emitter's, so each path sees
     the sun where it stood at its own time, and the shadows sweep across the floor. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="complex_sun" value="false"/>
    <default name="sun_aperture" value="0.5358"/>
    <default name="turbidity" value="4"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <float name="shutter_open" value="0"/>
        <float name="shutter_close" value="1"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4" target="0, 0.6, 0" up="0, 1, 0"/>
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
    <emitter type="timed_sunsky">
        <integer name="start_year" value="2024"/>
        <integer name="start_month" value="5"/>
        <integer name="start_day" value="14"/>
        <integer name="end_year" value="2024"/>
        <integer name="end_month" value="5"/>
        <integer name="end_day" value="24"/>
        <float name="window_start_time" value="9"/>
        <float name="window_end_time" value="17"/>
        <float name="shutter_open" value="0"/>
        <float name="shutter_close" value="1"/>
        <float name="latitude" value="46.52"/>
        <float name="longitude" value="6.57"/>
        <float name="timezone" value="2"/>
        <float name="turbidity" value="$turbidity"/>
        <rgb name="albedo" value="0.2, 0.3, 0.15"/>
        <float name="sun_aperture" value="$sun_aperture"/>
        <boolean name="complex_sun" value="$complex_sun"/>
        <transform name="to_world"><rotate x="1" angle="-90"/><rotate y="1" angle="30"/></transform>
    </emitter>
    <shape type="disk">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="0.35" z="0.4"/>
        <float name="radius" value="0.35"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.25"/><rotate y="1" angle="25"/>
            <translate x="0.3" y="0.25" z="-0.7"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.8"/></bsdf>
    </shape>
</scene>
